# expect: followers[0].name: expected a name of at most 64 letters, digits and _ (not 'leader'), found "wwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwww"...
# at: 7:12
duration: 10
leader:
  speed: 40
followers:
  - {name: wwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwww, relative: [-100, -100], target: [-50, -50]}
