# The teleopsim binary: the command registry, one *_command.cpp per command, worker processes and
# progress. Everything but main() is a library so tests can link it.
add_library(teleopsim_cli STATIC
  cli.cpp
  compare_command.cpp
  config_command.cpp
  flag_checks.cpp
  maneuver_command.cpp
  process_pool.cpp
  progress.cpp
  render_command.cpp
  report_command.cpp
  run_command.cpp
  sweep_command.cpp
  track_command.cpp
  tune_command.cpp)
target_link_libraries(teleopsim_cli PUBLIC teleopsim_video CLI11::CLI11)

add_executable(teleopsim main.cpp)
target_link_libraries(teleopsim PRIVATE teleopsim_cli)
install(TARGETS teleopsim RUNTIME DESTINATION bin)
