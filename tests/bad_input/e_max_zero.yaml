# expect: mpc.e_max: expected a number > 0, found 0
# at: 10:14
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
mpc: {e_max: 0}
