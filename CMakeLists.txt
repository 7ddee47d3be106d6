cmake_minimum_required(VERSION 3.25)
project(teleopsim VERSION 0.1.0 LANGUAGES C CXX)

option(TELEOPSIM_BUILD_GUI "Build the Dear ImGui GUI (needs GLFW)" OFF)
option(TELEOPSIM_BUILD_BENCHMARKS "Build the Google Benchmarks in tools/bench" ON)
option(TELEOPSIM_WERROR "Treat compiler warnings as errors" OFF)
option(TELEOPSIM_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
include(CTest)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(TELEOPSIM_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TELEOPSIM_BUILD_FUZZERS needs clang (-fsanitize=fuzzer): use the `fuzz` "
                      "preset (tools/fuzz), not ${CMAKE_CXX_COMPILER_ID}")
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Dependencies)

# Common flags for every project target: reproducible floating point (no FMA contraction).
add_library(teleopsim_options INTERFACE)
target_compile_options(teleopsim_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion -ffp-contract=off $<$<BOOL:${TELEOPSIM_WERROR}>:-Werror>)
target_include_directories(teleopsim_options INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# The binaries find their data next to themselves (app/config/data_dir.h): bin/../share/teleopsim.
# The build tree gets the installed layout as links into the source tree; report.py imports its
# teleopsim_report package from next to its resolved path, so the package needs no link.
set(TELEOPSIM_DATA_DESTINATION share/teleopsim)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/${TELEOPSIM_DATA_DESTINATION})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/assets
     ${CMAKE_BINARY_DIR}/${TELEOPSIM_DATA_DESTINATION}/assets SYMBOLIC)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/tools/report.py
     ${CMAKE_BINARY_DIR}/${TELEOPSIM_DATA_DESTINATION}/report.py SYMBOLIC)
install(DIRECTORY assets/ DESTINATION ${TELEOPSIM_DATA_DESTINATION}/assets)
install(PROGRAMS tools/report.py DESTINATION ${TELEOPSIM_DATA_DESTINATION})
install(DIRECTORY tools/teleopsim_report/ DESTINATION ${TELEOPSIM_DATA_DESTINATION}/teleopsim_report
        FILES_MATCHING PATTERN "*.py")

add_subdirectory(physics)
add_subdirectory(control)
add_subdirectory(render)
add_subdirectory(app)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
# the fuzz targets' replay tests run in every test build, the fuzzers themselves only with clang
if(BUILD_TESTING OR TELEOPSIM_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(TELEOPSIM_BUILD_BENCHMARKS)
  add_subdirectory(tools/bench)
endif()

# `cpack -G DEB` in the release tree: teleopsim_<version>_amd64.deb. The shared libraries'
# packages are computed by dpkg-shlibdeps; what the binary runs (ffmpeg for video, python3 with
# matplotlib and numpy for the report) is declared here.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME teleopsim)
set(CPACK_PACKAGE_VENDOR "teleopsim developers")
set(CPACK_PACKAGE_CONTACT "teleopsim developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "vehicle teleoperation under network delay: SRPT vs the Smith predictor, simulated")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "ffmpeg, python3, python3-matplotlib, python3-numpy")
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_CURRENT_SOURCE_DIR}/LICENSE)
include(CPack)
