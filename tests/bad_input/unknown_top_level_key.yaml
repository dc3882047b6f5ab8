# expect: durtion: expected a scenario key, found unknown key 'durtion'; did you mean 'duration'?
# at: 3:1
durtion: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
