# expect: followers[0].name: expected a name of at most 64 letters, digits and _, found nothing (a required key is missing)
# at: 7:5
duration: 10
leader:
  speed: 40
followers:
  - {relative: [-100, -100], target: [-50, -50]}
