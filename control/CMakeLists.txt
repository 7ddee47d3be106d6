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
# control/nmpc.cpp replaces one routine of MUMPS 5.5 (Ipopt's linear solver) by its symbol, so
# only when Ipopt's MUMPS is that version (the Debian 12 package).
find_library(TELEOPSIM_DMUMPS_5_5 NAMES dmumps_seq-5.5)
if(TELEOPSIM_DMUMPS_5_5)
  target_compile_definitions(teleopsim_control PUBLIC TELEOPSIM_MUMPS_5_5)
endif()
