# expect: name: expected a string, found 42
# at: 3:7
name: 42
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
