# expect: mpc.e_max: expected a finite number, found .inf
# at: 10:14
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
mpc: {e_max: .inf}
