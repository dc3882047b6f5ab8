# expect: followers[0].target: expected [x, y] (or formation.target for every follower), found nothing (a required key is missing)
# at: 7:5
duration: 10
leader:
  speed: 40
followers:
  - {name: f1, relative: [-100, -100]}
