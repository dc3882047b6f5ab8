# expect: follower.heading_deg: expected a number, found "north"
# at: 8:16
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
  heading_deg: north
formation:
  target: [-50, -50]
