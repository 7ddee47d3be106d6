teleopsim_add_test(physics_track_test
  aero_test.cpp
  input_file_test.cpp
  steer_rate_test.cpp
  steering_test.cpp
  track_def_test.cpp
  track_geometry_test.cpp
  track_projection_test.cpp
  tyre_test.cpp
  vehicle_aero_test.cpp
  LIBS teleopsim_physics)
