# expect: mpc.lambda_speed: expected a number >= 0, found -0.001
# at: 11:17
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
mpc:
  lambda_speed: -0.001
