# expect: datalink.delay: expected at most 100000 samples of dt = 0.2, found 1e6 (5000000 samples)
# at: 11:10
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
datalink:
  delay: 1e6
