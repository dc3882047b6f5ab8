# src/scenario: every settings struct's validate() (the model's, the controllers' and the
# scenario's), field by field, against its documented range.
formation_add_test(test_scenario SOURCES settings_validate_test.cpp LIBS formation::scenario)
