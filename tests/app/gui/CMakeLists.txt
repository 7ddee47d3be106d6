# The GUI's state and windows under ImGui's null backend: built and run in every build, so the
# GUI code cannot rot when teleopsim-gui itself is not built.
teleopsim_add_test(gui_app_test gui_app_test.cpp LIBS teleopsim_gui)

# teleopsim-gui itself in a real window under Xvfb (label gui; tools/test runs these).
if(TELEOPSIM_BUILD_GUI)
  find_program(TELEOPSIM_XVFB_RUN xvfb-run)
  if(NOT TELEOPSIM_XVFB_RUN)
    message(FATAL_ERROR "the GUI smoke test needs xvfb-run: apt-get install xvfb xauth (or run tools/setup)")
  endif()
  add_executable(gui_smoke_test gui_smoke_test.cpp)
  target_link_libraries(gui_smoke_test PRIVATE teleopsim_options teleopsim_render GTest::gtest_main)
  target_compile_definitions(gui_smoke_test PRIVATE
    TELEOPSIM_GUI_BINARY="$<TARGET_FILE:teleopsim-gui>" TELEOPSIM_XVFB_RUN="${TELEOPSIM_XVFB_RUN}")
  add_dependencies(gui_smoke_test teleopsim-gui)
  gtest_discover_tests(gui_smoke_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS gui)
endif()
