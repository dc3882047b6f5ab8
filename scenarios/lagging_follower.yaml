# A follower that cannot keep up with its reference (MMPC's time vs state scheduling).
# The leader flies straight; the follower starts 300 m behind and 100 m to the right and must form
# (-60, 30), but may fly at most 42 m/s (2 m/s faster than the leader): the reference (16) closes
# the gap in about 30 s, the aircraft needs well over 100 s. The paper's time schedule (32) picks
# the models of where the reference is at t_k + i dt, far ahead of where the aircraft is; the state
# schedule (`mpc.schedule: state`) weights the models by the distance of the predicted relative
# position from each characteristic point, so it uses the models of where the aircraft flies.
#
# Side by side: scripts/schedule_side_by_side.sh scenarios/lagging_follower.yaml
# (seed 1): MMPC time schedule settles at 126.4 s, IAE 16772 m s, y overshoot 66.4 m;
#           MMPC state schedule settles at 121.4 s, IAE 15429 m s, y overshoot 6.0 m.
# SMPC, AMPC and NMPC do not use the schedule (129.0 / 130.0 / 125.8 s).
name: lagging_follower
description: Follower 300 m behind with a 42 m/s speed limit; MMPC time vs state scheduling.
include: [../configs/paper.yaml]
duration: 200
leader:
  heading: 0
follower:
  relative: [-300, -100]
formation:
  target: [-60, 30]
limits:
  speed: [35, 42]
controllers: [smpc, mmpc, ampc, nmpc]
