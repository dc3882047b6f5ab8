# expect: follower.speed: expected a speed within limits.speed [35, 45], found 50
# at: 8:10
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
  speed: 50
formation:
  target: [-50, -50]
