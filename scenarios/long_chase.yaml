# A long chase: the follower starts 2 km behind the leader and must close to 50 m behind. With
# both at 40 m/s and the speed limited to 45 m/s, closing takes minutes at the limit: the
# reference (16) runs far ahead of what the aircraft can do, the speed bound is active for most
# of the run, and the characteristic points (on the x reference) are spread along the whole
# approach.
#
# `compare` (seed 1): no winner in this run (IAE ratio 0.9999, both settle at 393.4 s); with
# `--set mpc.smpc_point=initial` still no winner in this run (0.996), though SMPC never gets
# within 2 m (final error 7.8 m).
name: long_chase
description: Straight leader; follower from 2000 m behind to 50 m behind.
include: [../configs/paper.yaml]
duration: 600
leader:
  heading: 0
follower:
  relative: [-2000, 0]
formation:
  target: [-50, 0]
