# expect: datalink.mean_burst_length: expected a number >= 1, found 0.5
# at: 11:22
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
datalink:
  mean_burst_length: 0.5
