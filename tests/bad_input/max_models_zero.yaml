# expect: mpc.max_models: expected an integer >= 1, found 0
# at: 11:15
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
mpc:
  max_models: 0
