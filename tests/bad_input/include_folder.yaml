# expect: include[0]: expected a readable file, found "includes"
# at: 3:11
include: [includes]
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
