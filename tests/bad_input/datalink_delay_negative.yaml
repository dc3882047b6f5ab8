# expect: datalink.delay: expected a number >= 0, found -0.2
# at: 11:10
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
datalink:
  delay: -0.2
