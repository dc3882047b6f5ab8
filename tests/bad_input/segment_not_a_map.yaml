# expect: leader.path[0]: expected a segment map {duration, turn_rate, speed}, found 20
# at: 7:7
duration: 10
leader:
  speed: 40
  path:
    - 20
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
