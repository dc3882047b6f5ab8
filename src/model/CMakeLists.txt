formation_add_library(model
  SOURCES unicycle.cpp relative.cpp plant.cpp linear_model.cpp relative_step.cpp
  PUBLIC Eigen3::Eigen)
