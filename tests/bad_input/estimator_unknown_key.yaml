# expect: estimator.process_noise: expected a key of estimator, found unknown key 'process_noise'
# at: 12:3
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
estimator:
  kind: kalman
  process_noise: 1
