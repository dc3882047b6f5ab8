# A leader S-turn: 10 s straight, 30 s turning left at 0.05 rad/s, 60 s turning right, 30 s left,
# then straight, while the follower forms up from (-100, -60) to (-40, -40). The controllers
# predict with the leader flying straight (14); the turns are disturbances the feedback
# correction (37)-(38) must absorb.
#
# `compare` (seed 1): no winner in this run (IAE ratio 0.995, both settle at 29 s); with
# `--set mpc.smpc_point=initial` also no winner in this run (1.001).
name: s_turn
description: Leader S-turn at 0.05 rad/s; follower from (-100, -60) to (-40, -40).
include: [../configs/paper.yaml]
duration: 160
leader:
  heading: 0
  path:
    - {duration: 10}
    - {duration: 30, turn_rate: 0.05}
    - {duration: 60, turn_rate: -0.05}
    - {duration: 30, turn_rate: 0.05}
follower:
  relative: [-100, -60]
formation:
  target: [-40, -40]
