# expect: datalink.delay: expected a multiple of dt = 0.2, found 0.3 (1.5 samples)
# at: 11:10
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
datalink:
  delay: 0.3
