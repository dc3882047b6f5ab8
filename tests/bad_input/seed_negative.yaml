# expect: seed: expected an integer >= 0, found -1
# at: 4:7
duration: 10
seed: -1
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
