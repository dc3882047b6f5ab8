# Formation reconfiguration (the paper's future work). A leader flying straight east at
# 40 m/s and four followers that start in a loose box 100-150 m behind it. They first form a vee,
# then at t = 60 s three of them are given new targets and the vee becomes a left echelon:
#
#   vee (t < 60 s)            echelon (t >= 60 s)
#   f1 (-40,  30)             f1 (-40,   30)   (unchanged)
#   f2 (-40, -30)             f2 (-80,   60)   crosses behind f1 to the left side
#   f3 (-80,  60)             f3 (-120,  90)
#   f4 (-80, -60)             f4 (-160, 120)   the longest move: 80 m back, 180 m across
#
# At each event the follower's reference (16) restarts from its measured position and an MMPC
# recomputes its characteristic points. Each follower runs its own controller against the leader
# (no collision avoidance): the file's /<controller>/separation/ datasets and the formation's
# min_separation_m show how close any two aircraft came.
name: reconfigure_vee
description: Leader and four followers; vee, then left echelon from t = 60 s.
include: [../configs/paper.yaml]
duration: 140
leader:
  position: [0, 0]
  heading: 0
followers:
  - {name: f1, relative: [-100, 40], target: [-40, 30]}
  - {name: f2, relative: [-100, -40], target: [-40, -30]}
  - {name: f3, relative: [-150, 80], target: [-80, 60]}
  - {name: f4, relative: [-150, -80], target: [-80, -60]}
events:
  - {time: 60, follower: f2, target: [-80, 60]}
  - {time: 60, follower: f3, target: [-120, 90]}
  - {time: 60, follower: f4, target: [-160, 120]}
controllers: [smpc, mmpc, ampc, nmpc]
