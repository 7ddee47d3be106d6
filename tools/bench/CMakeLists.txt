# Google Benchmarks: performance figures are printed here, never asserted by timed unit tests.
add_executable(teleopsim-bench
  nmpc_bench.cpp
  nmpc_replay_bench.cpp
  render_bench.cpp
  track_bench.cpp
  vehicle_bench.cpp)
target_link_libraries(teleopsim-bench PRIVATE teleopsim_cli
                      benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(teleopsim-bench PRIVATE TELEOPSIM_ASSET_DIR="${CMAKE_SOURCE_DIR}/assets")
