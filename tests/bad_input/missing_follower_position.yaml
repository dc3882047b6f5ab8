# expect: follower.relative: expected [x, y] (or follower.position: [x, y]), found nothing
# at: 7:3
duration: 10
leader:
  speed: 40
follower:
  heading: 0
formation:
  target: [-50, -50]
