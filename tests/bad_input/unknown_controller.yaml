# expect: controllers[1]: expected a controller name (one of {controllers}), found "pid"
# at: 10:21
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
controllers: [smpc, pid]
