# expect: mpc.horizn: expected a key of mpc, found unknown key 'horizn'; did you mean 'horizon'?
# at: 11:3
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
mpc:
  horizn: 5
