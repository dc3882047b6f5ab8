# expect: leader.heading: expected a finite number, found .nan
# at: 6:12
duration: 10
leader:
  speed: 40
  heading: .nan
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
