# expect: formation.target[0]: expected a finite number, found .nan
# at: 9:12
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [.nan, -50]
