# One test binary for app/, its sources mirroring app/'s folders.
teleopsim_add_test(app_test
  cli/bad_input_test.cpp
  cli/compare_command_test.cpp
  cli/maneuver_command_test.cpp
  cli/run_command_test.cpp
  cli/sweep_resume_test.cpp
  cli/track_command_test.cpp
  cli/tune_command_test.cpp
  config/config_output_test.cpp
  config/config_test.cpp
  config/config_value_test.cpp
  config/data_dir_test.cpp
  config/network_loss_keys_test.cpp
  config/vehicle_keys_test.cpp
  io/atomic_file_test.cpp
  io/run_csv_test.cpp
  io/run_directory_test.cpp
  sim/closed_loop_test.cpp
  sim/human_mode_test.cpp
  sim/maneuver_test.cpp
  sim/outage_closed_loop_test.cpp
  sim/region_rules_test.cpp
  sim/vehicle_reference.cpp
  video/video_test.cpp
  LIBS teleopsim_cli)
add_dependencies(app_test teleopsim)
target_compile_definitions(app_test PRIVATE TELEOPSIM_PROJECT_VERSION="${PROJECT_VERSION}")
add_subdirectory(gui)
