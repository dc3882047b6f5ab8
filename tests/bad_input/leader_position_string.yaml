# expect: leader.position: expected a list of 2 numbers [x, y], found "here"
# at: 5:13
duration: 10
leader:
  position: here
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
