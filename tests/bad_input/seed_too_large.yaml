# expect: seed: expected an integer in [0, 18446744073709551615], found 18446744073709551616
# at: 10:7
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
seed: 18446744073709551616
