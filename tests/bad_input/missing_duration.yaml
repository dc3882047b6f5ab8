# expect: duration: expected a number > 0, found nothing (a required key is missing)
# at: 4:1
# the duration line is missing
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
