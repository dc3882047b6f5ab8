# expect: include[0]: expected a file path, found 5
# at: 3:11
include: [5]
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
