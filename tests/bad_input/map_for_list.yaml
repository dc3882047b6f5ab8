# expect: controllers: expected a non-empty list of controller names ({controllers}), found a map
# at: 10:14
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
controllers: {smpc: true}
