# control/: delay channel, driver models, Smith predictor, speed controller and the Ipopt NMPC.
add_library(teleopsim_control STATIC
  delay_model.cpp
  disturbance_estimator.cpp
  drivers.cpp
  gains_table.cpp
  human_operator.cpp
  kinematic_model.cpp
  nmpc.cpp
  nmpc_derivatives.cpp
  nmpc_problem.cpp
  reference_pose_decider.cpp
  smith_predictor.cpp
  speed_controller.cpp
  srpt_controller.cpp)
target_link_libraries(teleopsim_control
  PUBLIC teleopsim_options teleopsim_physics PkgConfig::IPOPT
  PRIVATE tomlplusplus::tomlplusplus)
if(TELEOPSIM_MUMPS_5_5)
  target_compile_definitions(teleopsim_control PUBLIC TELEOPSIM_MUMPS_5_5)
  # the executables export the stub, so libdmumps' own calls bind to it with any linker
  target_link_options(teleopsim_control INTERFACE
    "LINKER:--export-dynamic-symbol=__dmumps_save_restore_MOD_dmumps_compute_memory_save")
endif()
