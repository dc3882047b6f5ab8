# expect: events[0].time: expected a time in [0, duration = 10) s, found 10
# at: 9:12
duration: 10
leader:
  speed: 40
follower: {relative: [-100, -100]}
formation: {target: [-50, -50]}
events:
  - {time: 10, target: [-60, 30]}
