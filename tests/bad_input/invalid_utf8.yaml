# expect: expected a YAML text file (UTF-8), found binary data (byte 0xff)
# at: 10:18
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
description: "cafÿþ"
