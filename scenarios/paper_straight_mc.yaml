# Monte Carlo of paper scenario 1 (docs/monte-carlo.md): 200 paired flights of
# paper_straight.yaml, each with its own noise seed (runs i = 0..199 use seed 1 + i).
# `formation-sim compare` on the result gives the paired SMPC-vs-MMPC verdict.
name: paper_straight_mc
include: [paper_straight.yaml]
monte_carlo:
  runs: 200
