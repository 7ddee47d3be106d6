# app/: the simulation loop, configuration, run output and scene building (teleopsim_app, shared
# with the GUI), and the command line (teleopsim_cli). Everything but main() is a library so tests
# can link it.
add_library(teleopsim_app STATIC
  atomic_file.cpp
  closed_loop.cpp
  config.cpp
  config_keys.cpp
  config_schema.cpp
  config_text.cpp
  csv_cursor.cpp
  data_dir.cpp
  human_input.cpp
  maneuver.cpp
  maneuver_keys.cpp
  process_pool.cpp
  progress.cpp
  run_comparison.cpp
  run_keys.cpp
  run_output.cpp
  run_settings.cpp
  run_setup.cpp
  scene_builder.cpp
  timeseries_reader.cpp
  track_report.cpp
  vehicle_keys.cpp)
target_link_libraries(teleopsim_app
  PUBLIC teleopsim_options teleopsim_version teleopsim_physics teleopsim_control teleopsim_render
         tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json CLI11::CLI11)

# The commands of the teleopsim binary; the video and re-render ones draw headless through OSMesa.
add_library(teleopsim_cli STATIC
  cli.cpp
  compare_command.cpp
  render_command.cpp
  report_command.cpp
  run_command.cpp
  sweep_command.cpp
  tune_command.cpp
  video_output.cpp)
target_link_libraries(teleopsim_cli PUBLIC teleopsim_app teleopsim_render_osmesa CLI11::CLI11)

add_executable(teleopsim main.cpp)
target_link_libraries(teleopsim PRIVATE teleopsim_cli)
install(TARGETS teleopsim RUNTIME DESTINATION bin)

add_subdirectory(gui)
