# expect: datalink.mean_burst_length: expected a number >= loss_probability / (1 - loss_probability) = 4, found 2
# at: 12:22
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
datalink:
  loss_probability: 0.8
  mean_burst_length: 2
