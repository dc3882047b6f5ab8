# expect: mpc.horizon: expected an integer, found "abc"
# at: includes/bad_horizon.yaml:3:12
include: [includes/bad_horizon.yaml]
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
