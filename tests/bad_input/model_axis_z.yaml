# expect: mpc.model_axis: expected one of auto, x, y, found "z"
# at: 11:15
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
mpc:
  model_axis: z
