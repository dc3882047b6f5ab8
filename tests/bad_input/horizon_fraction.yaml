# expect: mpc.horizon: expected an integer, found 3.5
# at: 11:12
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
mpc:
  horizon: 3.5
