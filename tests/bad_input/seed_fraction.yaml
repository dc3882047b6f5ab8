# expect: seed: expected an integer, found 1.5
# at: 10:7
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
seed: 1.5
