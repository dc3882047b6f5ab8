# expect: expected a string key, found a list of 2 items as a key
# at: 10:1
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
[a, b]: 3
