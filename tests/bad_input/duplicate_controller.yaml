# expect: controllers[1]: expected each controller once, found "mmpc" again
# at: 10:21
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
controllers: [mmpc, mmpc]
