# expect: events[1].time: expected one event per follower and sample, found a second event for follower at sample 25
# at: 10:12
duration: 10
leader:
  speed: 40
follower: {relative: [-100, -100]}
formation: {target: [-50, -50]}
events:
  - {time: 5, target: [-60, 30]}
  - {time: 4.99, target: [-60, 20]}
