teleopsim_add_test(physics_track_test
  input_file_test.cpp
  steer_rate_test.cpp
  track_def_test.cpp
  track_geometry_test.cpp
  track_projection_test.cpp
  tyre_test.cpp
  LIBS teleopsim_physics)
