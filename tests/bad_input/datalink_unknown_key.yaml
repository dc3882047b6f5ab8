# expect: datalink.delay_s: expected a key of datalink, found unknown key 'delay_s' (valid keys: delay, loss_probability, mean_burst_length, on_loss)
# at: 11:3
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
datalink:
  delay_s: 0.4
