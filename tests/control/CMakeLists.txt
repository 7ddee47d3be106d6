teleopsim_add_test(control_test
  delay_loss_test.cpp
  delay_test.cpp
  drivers_test.cpp
  grip_test.cpp
  human_operator_test.cpp
  nmpc_closed_loop_test.cpp
  nmpc_problem_test.cpp
  nmpc_stubs_test.cpp
  nmpc_test.cpp
  reference_pose_decider_test.cpp
  smith_predictor_test.cpp
  speed_controller_test.cpp
  srpt_controller_test.cpp
  LIBS teleopsim_control)
if(TELEOPSIM_MUMPS_5_5)
  # the MUMPS stub's test calls MUMPS' C interface itself
  target_link_libraries(control_test PRIVATE ${TELEOPSIM_DMUMPS_5_5})
endif()
