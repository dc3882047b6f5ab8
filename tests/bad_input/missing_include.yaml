# expect: include: expected a readable file, found "includes/does_not_exist.yaml"
# at: 3:10
include: includes/does_not_exist.yaml
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
