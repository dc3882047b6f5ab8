# expect: invalid YAML: end of sequence flow not found
# at: 11:1
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50

