# physics/: track geometry and surface, the Bullet world, vehicle, tyres, aero and gust; units.h,
# the conversions and constants physics, control and app share; input_file.h and names.h, how
# every layer above reads an input file and checks the names it gives.
add_library(teleopsim_physics STATIC
  aero.cpp
  input_file.cpp
  names.cpp
  drive_control.cpp
  environment.cpp
  steer_rate.cpp
  steering_actuator.cpp
  track.cpp
  track_def.cpp
  track_grid.cpp
  tyre.cpp
  vehicle.cpp)
target_link_libraries(teleopsim_physics
  PUBLIC teleopsim_options Eigen3::Eigen PkgConfig::BULLET
  PRIVATE tomlplusplus::tomlplusplus)
