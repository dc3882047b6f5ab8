# expect: leader.speed: expected a number > 0, found nothing (a required key is missing)
# at: 5:3
duration: 10
leader:
  heading: 0
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
