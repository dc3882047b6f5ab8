# Where MMPC helps (docs/monte-carlo.md): lateral_reposition.yaml with SMPC linearized at the
# initial point, the case where its single model and MMPC's blend differ most, and the
# follower's start drawn uniformly across the leader's track (60 to 100 m behind, 200 m either
# side) for 200 paired flights. `scripts/plot.py` maps the paired IAE difference over the start.
name: lateral_map_mc
include: [lateral_reposition.yaml]
mpc:
  smpc_point: initial
monte_carlo:
  runs: 200
  vary:
    follower.relative: {uniform: [[-100, -200], [-60, 200]]}
