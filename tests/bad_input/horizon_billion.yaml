# expect: mpc.horizon: expected an integer in [1, 200], found 1000000000
# at: 11:12
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
mpc:
  horizon: 1000000000
