# The multi-rate closed loop of one run (every mode), its settings, the models' parameters, the
# region rules and the frame schedule it is built from, and the vehicle maneuvers.
add_library(teleopsim_sim STATIC
  closed_loop.cpp
  frame_schedule.cpp
  loop_params.cpp
  maneuver.cpp
  region_rules.cpp
  run_settings.cpp)
target_link_libraries(teleopsim_sim
  PUBLIC teleopsim_options teleopsim_physics teleopsim_control nlohmann_json::nlohmann_json)
