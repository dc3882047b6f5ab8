# src/model: the plant, the relative kinematics, the exact one-sample map, the linear models.
formation_add_test(test_model
  SOURCES plant_test.cpp model_test.cpp relative_step_test.cpp linearization_test.cpp
  LIBS formation::model)

# docs/model.md's equation -> file/function table names only files and functions that exist
# (scripts/check_model_table.py; its self-test shows a missing function is reported).
add_test(NAME model_equation_table
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_model_table.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME model_equation_table_self_test
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_model_table.py --self-test)
set_tests_properties(model_equation_table model_equation_table_self_test PROPERTIES LABELS unit)
