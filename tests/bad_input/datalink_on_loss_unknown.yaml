# expect: datalink.on_loss: expected one of hold, predict, found "drop"
# at: 11:12
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
datalink:
  on_loss: drop
