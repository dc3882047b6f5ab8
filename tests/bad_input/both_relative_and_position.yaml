# expect: follower.position: expected exactly one of follower.relative and follower.position, found both
# at: 8:13
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
  position: [-100, -100]
formation:
  target: [-50, -50]
