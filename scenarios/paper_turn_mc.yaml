# Monte Carlo of paper scenario 2 (docs/monte-carlo.md): 200 paired flights of paper_turn.yaml,
# each with its own noise seed (runs i = 0..199 use seed 1 + i).
name: paper_turn_mc
include: [paper_turn.yaml]
monte_carlo:
  runs: 200
