# expect: leader.speed: expected each key once in a map, found 'speed' again
# at: 6:3
duration: 10
leader:
  speed: 40
  speed: 45
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
