# expect: mpc.horizon: expected an integer, found 1e9
# at: 11:12
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
mpc:
  horizon: 1e9
