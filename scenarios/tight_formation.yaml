# A tight formation: the follower closes to 10 m behind and 5 m to the left of the leader while
# the leader makes a gentle turn. Minimum separation matters here: watch min_separation_m and the
# overshoot on x (an overshoot of 10 m would be a collision).
#
# `compare` (seed 1): no winner in this run (IAE ratio 1.012, MMPC slightly worse, both settle
# at 26.4 s); with `--set mpc.smpc_point=initial` also no winner in this run (1.031: SMPC's
# IAE is lower but it settles later, 26.6 s).
name: tight_formation
description: Follower from (-60, -30) to (-10, 5); leader turning gently after 30 s.
include: [../configs/paper.yaml]
duration: 120
leader:
  heading: 0
  path:
    - {duration: 30}
    - {duration: 60, turn_rate: 0.02}
follower:
  relative: [-60, -30]
formation:
  target: [-10, 5]
