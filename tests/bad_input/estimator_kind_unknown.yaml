# expect: estimator.kind: expected one of none, kalman, found "ekf"
# at: 11:9
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
estimator:
  kind: ekf
