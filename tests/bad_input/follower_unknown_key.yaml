# expect: followers[0].taget: expected a key of followers[0], found unknown key 'taget'; did you mean 'target'?
# at: 7:40
duration: 10
leader:
  speed: 40
followers:
  - {name: f1, relative: [-100, -100], taget: [-50, -50]}
