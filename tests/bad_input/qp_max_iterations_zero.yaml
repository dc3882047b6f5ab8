# expect: mpc.qp_max_iterations: expected an integer >= 1, found 0
# at: 11:22
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
mpc:
  qp_max_iterations: 0
