# expect: followers[0].speed: expected a speed within followers[0].limits.speed [30, 38], found 40 (the default, leader.speed)
# at: 5:10
duration: 10
leader:
  speed: 40
followers:
  - {name: f1, relative: [-100, -100], target: [-50, -50], limits: {speed: [30, 38]}}
