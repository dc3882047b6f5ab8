# Helper of set_cases.txt (not a case): a valid scenario that each --set case breaks.
duration: 10
leader:
  speed: 40
  heading: 0
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
