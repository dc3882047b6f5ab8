# expect: mpc.warm_start: expected true or false, found "yes"
# at: 11:15
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
mpc:
  warm_start: "yes"
