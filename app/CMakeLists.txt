# app/: command line, configuration, reports. Everything but main() is a library so tests can link it.
add_library(teleopsim_app STATIC
  atomic_file.cpp
  closed_loop.cpp
  cli.cpp
  config.cpp
  config_keys.cpp
  config_schema.cpp
  maneuver.cpp
  maneuver_keys.cpp
  process_pool.cpp
  progress.cpp
  render_command.cpp
  report_command.cpp
  run_command.cpp
  run_keys.cpp
  run_output.cpp
  run_settings.cpp
  scene_builder.cpp
  sweep_command.cpp
  config_text.cpp
  csv_cursor.cpp
  human_input.cpp
  run_setup.cpp
  timeseries_reader.cpp
  track_report.cpp
  tune_command.cpp
  vehicle_keys.cpp
  video_output.cpp)
target_link_libraries(teleopsim_app
  PUBLIC teleopsim_options teleopsim_physics teleopsim_control teleopsim_render
         tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json CLI11::CLI11)

add_executable(teleopsim main.cpp)
target_link_libraries(teleopsim PRIVATE teleopsim_app)
