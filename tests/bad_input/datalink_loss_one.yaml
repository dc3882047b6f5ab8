# expect: datalink.loss_probability: expected a number in [0, 1), found 1
# at: 11:21
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
datalink:
  loss_probability: 1
