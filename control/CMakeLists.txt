# control/: delay channel, driver models, Smith predictor, speed controller and the Ipopt NMPC.
add_library(teleopsim_control STATIC
  delay_model.cpp
  disturbance_estimator.cpp
  drivers.cpp
  gains_table.cpp
  human_operator.cpp
  kinematic_model.cpp
  nmpc.cpp
  nmpc_problem.cpp
  reference_pose_decider.cpp
  smith_predictor.cpp
  speed_controller.cpp
  srpt_controller.cpp)
target_link_libraries(teleopsim_control
  PUBLIC teleopsim_options teleopsim_physics PkgConfig::IPOPT
  PRIVATE tomlplusplus::tomlplusplus)
