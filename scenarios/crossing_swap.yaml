# Two pairs of followers swap sides behind a leader flying straight east at 40 m/s. Each pair
# starts side by side, one on each side of the leader's track, and each follower's target is its
# partner's place a few metres further back or forward, so the two must cross each other's path:
#
#   start                     target
#   f1 (-50,  40)             f1 (-54, -40)    left to right
#   f2 (-54, -40)             f2 (-50,  40)    right to left: meets f1 near the track
#   f3 (-100, 25)             f3 (-104, -25)
#   f4 (-104, -25)            f4 (-100,  25)
#
# Each follower runs its own controller against the leader (no separation between followers):
# the file's /<controller>/separation/ datasets and the formation's min_separation_m show how
# close the crossing aircraft come.
name: crossing_swap
description: Leader and two pairs of followers that swap sides behind it, crossing paths.
include: [../configs/paper.yaml]
duration: 60
leader:
  position: [0, 0]
  heading: 0
followers:
  - {name: f1, relative: [-50, 40], target: [-54, -40]}
  - {name: f2, relative: [-54, -40], target: [-50, 40]}
  - {name: f3, relative: [-100, 25], target: [-104, -25]}
  - {name: f4, relative: [-104, -25], target: [-100, 25]}
controllers: [smpc, mmpc, ampc, nmpc]
