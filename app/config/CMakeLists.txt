# The configuration: schema, TOML layers, every key, the data directory, and the settings of a
# run built from a resolved configuration.
add_library(teleopsim_config STATIC
  config.cpp
  config_keys.cpp
  config_schema.cpp
  config_text.cpp
  data_dir.cpp
  maneuver_keys.cpp
  run_keys.cpp
  run_setup.cpp
  vehicle_keys.cpp)
target_link_libraries(teleopsim_config
  PUBLIC teleopsim_sim tomlplusplus::tomlplusplus CLI11::CLI11)
