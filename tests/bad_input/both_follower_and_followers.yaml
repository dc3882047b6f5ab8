# expect: followers: expected exactly one of follower and followers, found both
# at: 9:3
duration: 10
leader:
  speed: 40
follower: {relative: [-100, -100]}
formation: {target: [-50, -50]}
followers:
  - {name: f1, relative: [-100, -100]}
