# expect: leader.path[1].duration: expected a number >= 0, found -5
# at: 8:18
duration: 10
leader:
  speed: 40
  path:
    - {duration: 20}
    - {duration: -5, turn_rate: 0.01}
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
