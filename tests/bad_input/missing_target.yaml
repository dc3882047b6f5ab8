# expect: formation.target: expected [x, y], found nothing (a required key is missing)
# at: 3:1
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
