# app/gui: the GUI's state and windows (teleopsim_gui, no window system, always built so its
# null-backend test keeps it compiling) and, with TELEOPSIM_BUILD_GUI, the GLFW program.
add_library(teleopsim_gui STATIC
  gui_app.cpp
  gui_panels.cpp
  human_stick.cpp
  live_session.cpp
  plot_history.cpp
  replay_session.cpp)
target_link_libraries(teleopsim_gui PUBLIC teleopsim_io)

if(TELEOPSIM_BUILD_GUI)
  add_executable(teleopsim-gui gui_main.cpp glfw_context.cpp)
  # libGL provides the renderer's GL entry points here; libOSMesa must never be linked
  target_link_libraries(teleopsim-gui PRIVATE teleopsim_gui PkgConfig::GLFW OpenGL::GL CLI11::CLI11)
  install(TARGETS teleopsim-gui RUNTIME DESTINATION bin)
endif()
