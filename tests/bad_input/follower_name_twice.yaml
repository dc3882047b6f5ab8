# expect: followers[1].name: expected a name no other follower has, found "f1" again
# at: 8:12
duration: 10
leader:
  speed: 40
followers:
  - {name: f1, relative: [-100, -100], target: [-50, -50]}
  - {name: f1, relative: [-100, 100], target: [-50, 50]}
