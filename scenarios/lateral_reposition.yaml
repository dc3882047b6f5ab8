# Large lateral repositioning: the leader flies straight; the follower, 60 m behind, moves from
# 150 m to its right to 150 m to its left. The reference demands far more lateral speed than the
# yaw-rate and speed limits give, and the relative position sweeps across a wide range, so a
# single model linearized at one point (the target, or with `--set mpc.smpc_point=initial` the
# start) is far from where the aircraft flies for much of the run: the weakness MMPC's blended
# models are meant to remove. Try both SMPC points.
#
# `compare` (seed 1, this file as is): no winner in this run -- MMPC settles at 83 s against
# SMPC's 101 s but its IAE is only 1.2% lower (2696.6 vs 2730.4 m s), inside the 2% tolerance.
# With `--set mpc.smpc_point=initial`: MMPC better in this run -- SMPC linearized at the start, where the
# turn rate moves x the other way, never settles (final error 3.8 km; IAE ratio 0.007).
name: lateral_reposition
description: Straight leader; follower from (-60, -150) to (-60, 150).
include: [../configs/paper.yaml]
duration: 150
leader:
  heading: 0
follower:
  relative: [-60, -150]
formation:
  target: [-60, 150]
