# Shared parameters of Ru et al. (2014), section 4: sampling 0.2 s, horizon 5, speeds in
# [35, 45] m/s, yaw rate in [-0.1, 0.1] rad/s, both aircraft at 40 m/s (the follower's speed
# defaults to the leader's), leader position noise +-0.5 m. The paper gives no xi, lambdas, e_max
# or speed step: these are our defaults (docs/scenario-format.md).
dt: 0.2
seed: 1
leader:
  speed: 40
reference:
  xi: 0.88
limits:
  speed: [35, 45]
  turn_rate: [-0.1, 0.1]
  speed_step: 0.5
mpc:
  horizon: 5
  lambda_speed: 1.0
  lambda_turn: 1000.0
  e_max: 5.0
sensors:
  leader_position_noise: 0.5
controllers: [smpc, mmpc]
