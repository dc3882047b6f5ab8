# expect: leader.path[0].speed: expected a number > 0, found 0
# at: 8:14
duration: 10
leader:
  speed: 40
  path:
    - duration: 20
      speed: 0
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
