# expect: plant.wind: expected a list of 2 numbers [x, y], found 5
# at: 8:15
duration: 10
leader:
  speed: 40
follower: {relative: [-100, -100]}
formation: {target: [-50, -50]}
plant: {wind: 5}
