# control/: delay channel, driver models, Smith predictor, speed controller and the Ipopt NMPC.
# Its sources arrive with the modes issues; the target already carries the dependency on Ipopt so
# that the library graph (physics <- control <- app) is fixed from the start.
add_library(teleopsim_control INTERFACE)
target_link_libraries(teleopsim_control INTERFACE teleopsim_options teleopsim_physics
                      PkgConfig::IPOPT)
