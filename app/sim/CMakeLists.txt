# The multi-rate closed loop of one run (every mode), its settings, and the vehicle maneuvers.
add_library(teleopsim_sim STATIC
  closed_loop.cpp
  maneuver.cpp
  run_settings.cpp)
target_link_libraries(teleopsim_sim
  PUBLIC teleopsim_options teleopsim_physics teleopsim_control nlohmann_json::nlohmann_json)
