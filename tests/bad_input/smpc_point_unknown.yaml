# expect: mpc.smpc_point: expected one of target, initial, found "middle"
# at: 11:15
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
mpc:
  smpc_point: middle
