cmake_minimum_required(VERSION 3.25)
project(teleopsim VERSION 0.1.0 LANGUAGES C CXX)

option(TELEOPSIM_BUILD_GUI "Build the Dear ImGui GUI (needs GLFW)" OFF)
option(TELEOPSIM_BUILD_BENCHMARKS "Build the Google Benchmarks in tools/bench" ON)
option(TELEOPSIM_WERROR "Treat compiler warnings as errors" OFF)
include(CTest)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Dependencies)

# Common flags for every project target: reproducible floating point (no FMA contraction).
add_library(teleopsim_options INTERFACE)
target_compile_options(teleopsim_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion -ffp-contract=off $<$<BOOL:${TELEOPSIM_WERROR}>:-Werror>)
target_include_directories(teleopsim_options INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
# Assets are found relative to the source tree unless TELEOPSIM_ASSETS overrides it at run time.
target_compile_definitions(teleopsim_options INTERFACE
  TELEOPSIM_ASSET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/assets"
  TELEOPSIM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  TELEOPSIM_VERSION="${PROJECT_VERSION}")

add_subdirectory(physics)
add_subdirectory(control)
add_subdirectory(render)
add_subdirectory(app)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(TELEOPSIM_BUILD_BENCHMARKS)
  add_subdirectory(tools/bench)
endif()
