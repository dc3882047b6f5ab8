# Model mismatch: the paper's turn scenario flown by a follower whose autopilot lags
# its commands (first order: 1 s on the speed, 0.5 s on the yaw rate) in a constant 8.9 m/s wind
# from the west-north-west (blowing towards [8, -4] m/s). The controllers keep their kinematic models. The wind carries both
# aircraft, so it does not move the relative position by itself; what it changes is what the
# follower receives of the leader over the datalink: GPS ground speed and course, which the
# controllers take for airspeed and heading. Each of the two, alone, keeps every controller
# from settling within 2 m (`--set plant.wind=[0,0]` or the time constants at 0 to separate them).
#
# `formation-sim run scenarios/turn_lag_wind.yaml` (seed 1): only AMPC is within 2 m at the end,
# and only at the last sample (settle 180 s); final errors: SMPC 3.94 m, MMPC 8.40 m, AMPC 1.98 m,
# NMPC 4.52 m;
# IAE: SMPC 1577.6, MMPC 1582.8, AMPC 1566.4, NMPC 1533.4 m s (ideal plant: 680-684).
name: turn_lag_wind
description: Paper turn scenario with autopilot lags (1 s speed, 0.5 s yaw rate) and an 8.9 m/s wind.
include: [paper_turn.yaml]
plant:
  speed_time_constant: 1.0
  turn_rate_time_constant: 0.5
  wind: [8, -4]
controllers: [smpc, mmpc, ampc, nmpc]
