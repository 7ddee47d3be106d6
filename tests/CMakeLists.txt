# Tests mirror the source tree; every test binary is registered with ctest.
include(GoogleTest)

# teleopsim_add_test(<name> <source>... LIBS <targets>...)
function(teleopsim_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE teleopsim_options ${ARG_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    TELEOPSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    TELEOPSIM_ASSET_DIR="${CMAKE_SOURCE_DIR}/assets"
    TELEOPSIM_BINARY="$<TARGET_FILE:teleopsim>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()

add_subdirectory(physics)
add_subdirectory(control)
add_subdirectory(app)
add_subdirectory(render)

# the report generator on a synthetic sweep (Debian's python3: tools/setup installs matplotlib)
find_program(TELEOPSIM_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME tools.report_selftest
         COMMAND ${TELEOPSIM_SYSTEM_PYTHON} ${CMAKE_SOURCE_DIR}/tools/report.py --selftest)
# the report on damaged inputs: FILE:LINE errors, exit status 1, nothing written (issue 16)
add_test(NAME tools.report_inputs
         COMMAND ${TELEOPSIM_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/report_inputs_test.py
                 ${CMAKE_SOURCE_DIR})
# the findings' verdicts on a synthetic sweep built for each verdict, and the committed report's
# verdicts recomputed from its sweep's fixture (issue 21)
add_test(NAME tools.report_findings
         COMMAND ${TELEOPSIM_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/report_findings_test.py
                 ${CMAKE_SOURCE_DIR})
add_test(NAME tools.report_paper_verdicts
         COMMAND ${TELEOPSIM_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/report_paper_test.py
                 ${CMAKE_SOURCE_DIR})

# tools/: the dependency check catches an undeclared package; an installed tree runs on its own
add_test(NAME tools.check_deps_selftest
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_deps_test.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR})
add_test(NAME tools.install
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/install_test.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR})
set_tests_properties(tools.install PROPERTIES SKIP_RETURN_CODE 77 LABELS install)
add_test(NAME tools.check_layers
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_layers_test.sh ${CMAKE_SOURCE_DIR})
