# Files: atomic writes, content hashes, CSV reading, run directories and sweep outputs, the stop
# signals, comparisons, the track report, the render scene of a run, and the version recorded in
# every output.
find_package(Git QUIET)
set(TELEOPSIM_VERSION_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
# rewritten at every build only when the revision changed, so nothing relinks otherwise
add_custom_target(teleopsim_version_source ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${TELEOPSIM_VERSION_SOURCE}
          -DPROJECT_VERSION=${PROJECT_VERSION} -DGIT=${GIT_EXECUTABLE}
          -P ${CMAKE_SOURCE_DIR}/cmake/WriteVersion.cmake
  BYPRODUCTS ${TELEOPSIM_VERSION_SOURCE}
  COMMENT "teleopsim: version ${PROJECT_VERSION}, git revision"
  VERBATIM)

add_library(teleopsim_io STATIC
  atomic_file.cpp
  content_hash.cpp
  csv_cursor.cpp
  experiment_id.cpp
  human_input.cpp
  run_comparison.cpp
  run_csv.cpp
  run_directory.cpp
  run_output.cpp
  scene_builder.cpp
  stop_signals.cpp
  timeseries_reader.cpp
  track_report.cpp
  ${TELEOPSIM_VERSION_SOURCE})
add_dependencies(teleopsim_io teleopsim_version_source)
target_link_libraries(teleopsim_io
  PUBLIC teleopsim_config teleopsim_sim teleopsim_render nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::LIBCRYPTO)
