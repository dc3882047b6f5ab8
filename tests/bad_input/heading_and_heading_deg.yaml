# expect: leader.heading_deg: expected only one of leader.heading and leader.heading_deg, found both
# at: 7:16
duration: 10
leader:
  speed: 40
  heading: 0
  heading_deg: 0
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
