# Paper scenario 2 (Ru et al. 2014, section 4.2): the leader flies 20 s straight along world x,
# turns for 100 s at pi/200 rad/s (a quarter turn), then flies straight along world y; the
# follower must form (-50, -50) within 40 s.
#
# Table 1 puts the follower at world (-100, -100) with the leader at the origin, heading 0, so (44)
# gives the relative state (-100, -100). The follower starts ALIGNED with the leader (heading 0),
# not at Table 1's pi/2: (44) assumes aligned headings, and a follower at pi/2 would swing the
# relative position hundreds of metres off (about 15 s at the yaw-rate limit, flying 40 m/s
# sideways), making the paper's 40 s formation impossible within the speed limits (docs/model.md, on
# Table 1's heading). scenarios/paper_turn_heading90.yaml keeps Table 1 literally as a stress case.
name: paper_turn
description: Leader 20 s straight, 100 s turning at pi/200 rad/s, then straight; follower to (-50, -50).
include: [../configs/paper.yaml]
duration: 180
leader:
  position: [0, 0]
  heading: 0
  path:
    - {duration: 20}
    - {duration: 100, turn_rate: 0.015707963267948967}   # pi/200 rad/s
    - {duration: 60}
follower:
  relative: [-100, -100]   # (44)
  heading: 0               # aligned with the leader
formation:
  target: [-50, -50]
