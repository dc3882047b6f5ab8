# expect: mpc.schedule: expected one of time, state, found "position"
# at: 8:17
duration: 10
leader:
  speed: 40
follower: {relative: [-100, -100]}
formation: {target: [-50, -50]}
mpc: {schedule: position}
