# expect: leader.path[0].turn_rate_deg: expected only one of leader.path[0].turn_rate and leader.path[0].turn_rate_deg, found both
# at: 7:53
duration: 10
leader:
  speed: 40
  path:
    - {duration: 5, turn_rate: 0.01, turn_rate_deg: 1}
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
