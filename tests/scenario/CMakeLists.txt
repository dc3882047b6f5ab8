# src/scenario: every settings struct's validate() (the model's, the controllers' and the
# scenario's), field by field, against its documented range.
formation_add_test(test_scenario SOURCES settings_validate_test.cpp LIBS formation::scenario)
# The feasibility warnings of `run` and `check` on hand-built scenarios.
formation_add_test(test_feasibility_warnings SOURCES feasibility_warnings_test.cpp
                   LIBS formation::scenario)
# How per-follower values make a formation's totals (compare and Monte Carlo), by hand.
formation_add_test(test_formation_totals SOURCES formation_totals_test.cpp LIBS formation::scenario)
