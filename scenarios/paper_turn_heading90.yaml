# Stress case: paper scenario 2 with Table 1 taken literally -- the follower at world
# (-100, -100) with heading pi/2 while the leader flies heading 0. The relative state then starts
# far from aligned flight and the formation cannot form within the paper's 40 s (docs/model.md,
# on Table 1's heading).
name: paper_turn_heading90
description: paper_turn with the follower at Table 1's heading pi/2 (not aligned with the leader).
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
  position: [-100, -100]        # world, Table 1
  heading: 1.5707963267948966   # pi/2, Table 1
formation:
  target: [-50, -50]
