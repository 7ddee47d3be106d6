teleopsim_add_test(app_test
  closed_loop_test.cpp
  compare_command_test.cpp
  config_test.cpp
  data_dir_test.cpp
  human_mode_test.cpp
  maneuver_command_test.cpp
  maneuver_test.cpp
  run_command_test.cpp
  track_command_test.cpp
  vehicle_keys_test.cpp
  video_test.cpp
  LIBS teleopsim_cli)
add_dependencies(app_test teleopsim)
target_compile_definitions(app_test PRIVATE TELEOPSIM_PROJECT_VERSION="${PROJECT_VERSION}")
add_subdirectory(gui)
