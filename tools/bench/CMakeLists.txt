# Google Benchmarks: performance figures are printed here, never asserted by timed unit tests.
add_executable(teleopsim-bench track_bench.cpp vehicle_bench.cpp)
target_link_libraries(teleopsim-bench PRIVATE teleopsim_physics benchmark::benchmark
                      benchmark::benchmark_main)
