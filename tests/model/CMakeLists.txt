# src/model: the plant, the relative kinematics, the exact one-sample map, the linear models.
formation_add_test(test_model
  SOURCES plant_test.cpp model_test.cpp relative_step_test.cpp linearization_test.cpp
  LIBS formation::model)
