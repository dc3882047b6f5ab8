# expect: plant.speed_time_constant: expected a number >= 0, found -0.5
# at: 8:30
duration: 10
leader:
  speed: 40
follower: {relative: [-100, -100]}
formation: {target: [-50, -50]}
plant: {speed_time_constant: -0.5}
