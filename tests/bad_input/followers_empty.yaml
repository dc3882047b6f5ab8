# expect: followers: expected a non-empty list of follower maps {name, relative, target, ...}, found an empty list
# at: 6:12
duration: 10
leader:
  speed: 40
followers: []
formation: {target: [-50, -50]}
