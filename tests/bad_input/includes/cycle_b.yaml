# Helper of cycle_a.yaml (not a case): includes it back.
include: ../cycle_a.yaml
