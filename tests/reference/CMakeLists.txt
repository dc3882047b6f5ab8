# src/reference: the reference (16), characteristic points (17)-(25), T-S weights (32)-(35).
formation_add_test(test_reference SOURCES model_set_test.cpp
  LIBS formation::reference formation::mpc)
