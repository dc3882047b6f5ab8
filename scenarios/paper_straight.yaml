# Paper scenario 1 (Ru et al. 2014, section 4.1): the leader flies straight at heading pi/4;
# the follower must form (-60, 30) -- 60 m behind, 30 m to the left -- within 40 s.
#
# Table 1 puts the follower at world (-100, -100) with the leader at the origin; (42) rotates that
# by the leader's heading into the relative state (-100*sqrt(2), 0). The follower starts ALIGNED
# with the leader (heading pi/4), not at Table 1's pi/2: (42) assumes aligned headings, and a
# follower at pi/2 would swing the relative position hundreds of metres off and make the 40 s
# formation impossible within the speed limits (docs/model.md, on Table 1's heading).
name: paper_straight
description: Leader straight at pi/4; follower from (-100*sqrt(2), 0) to (-60, 30).
include: [../configs/paper.yaml]
duration: 100
leader:
  position: [0, 0]
  heading: 0.7853981633974483   # pi/4
follower:
  relative: [-141.4213562373095, 0]   # (42): R(-pi/4) (-100, -100)
  heading: 0.7853981633974483         # aligned with the leader
formation:
  target: [-60, 30]
