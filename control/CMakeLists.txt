# control/: delay channel, driver models, Smith predictor, speed controller and the Ipopt NMPC.
add_library(teleopsim_control STATIC
  speed_controller.cpp)
target_link_libraries(teleopsim_control PUBLIC teleopsim_options teleopsim_physics PkgConfig::IPOPT)
