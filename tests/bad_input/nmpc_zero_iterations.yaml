# expect: mpc.nmpc_max_iterations: expected an integer >= 1, found 0
# at: 8:28
duration: 10
leader:
  speed: 40
follower: {relative: [-100, -100]}
formation: {target: [-50, -50]}
mpc: {nmpc_max_iterations: 0}
