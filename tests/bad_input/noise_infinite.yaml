# expect: sensors.leader_position_noise: expected a finite number, found .inf
# at: 11:26
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
sensors:
  leader_position_noise: .inf
