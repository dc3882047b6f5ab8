formation_add_library(reference
  SOURCES reference.cpp model_set.cpp
  PUBLIC formation::model Eigen3::Eigen)
