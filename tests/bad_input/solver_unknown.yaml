# expect: mpc.solver: expected one of active_set, nlopt, found "cplex"
# at: 11:11
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
mpc:
  solver: cplex
