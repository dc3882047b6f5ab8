# expect: include: expected no include cycle, found the cycle
# at: includes/cycle_b.yaml:2:10
include: includes/cycle_b.yaml
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
