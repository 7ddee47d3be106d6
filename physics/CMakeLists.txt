# physics/: track geometry and surface; later the Bullet world, vehicle, tyres, aero and gust.
add_library(teleopsim_physics STATIC
  steer_rate.cpp
  track.cpp
  track_def.cpp
  track_grid.cpp)
target_link_libraries(teleopsim_physics
  PUBLIC teleopsim_options Eigen3::Eigen PkgConfig::BULLET
  PRIVATE tomlplusplus::tomlplusplus)
