add_library(formation_mpc condensed_qp.cpp affine_condensed_qp.cpp applied_command.cpp controller.cpp
                          nmpc_controller.cpp)
add_library(formation::mpc ALIAS formation_mpc)
target_include_directories(formation_mpc PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(formation_mpc PUBLIC formation::reference formation::qp formation::model
                      Eigen3::Eigen PRIVATE NLopt::nlopt formation_warnings)
target_compile_features(formation_mpc PUBLIC cxx_std_17)
