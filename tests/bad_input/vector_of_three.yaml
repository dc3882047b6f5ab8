# expect: formation.target: expected a list of 2 numbers [x, y], found a list of 3 items
# at: 9:11
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50, 0]
