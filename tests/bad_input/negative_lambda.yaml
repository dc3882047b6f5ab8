# expect: mpc.lambda_turn: expected a number >= 0, found -1
# at: 11:16
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
mpc:
  lambda_turn: -1
