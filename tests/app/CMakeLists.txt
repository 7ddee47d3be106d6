teleopsim_add_test(app_test
  closed_loop_test.cpp
  compare_command_test.cpp
  config_test.cpp
  human_mode_test.cpp
  maneuver_command_test.cpp
  maneuver_test.cpp
  run_command_test.cpp
  track_command_test.cpp
  vehicle_keys_test.cpp
  video_test.cpp
  LIBS teleopsim_cli)
add_dependencies(app_test teleopsim)
add_subdirectory(gui)
