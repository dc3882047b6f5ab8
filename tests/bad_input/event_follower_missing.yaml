# expect: events[0].follower: expected a follower name (f1), found nothing (a required key is missing)
# at: 9:5
duration: 10
leader:
  speed: 40
followers:
  - {name: f1, relative: [-100, -100], target: [-50, -50]}
events:
  - {time: 5, target: [-60, 30]}
