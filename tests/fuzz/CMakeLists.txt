# Fuzz targets (one <name>_fuzz.cpp per reader, each defining LLVMFuzzerTestOneInput) and their
# replay. With TELEOPSIM_BUILD_FUZZERS (clang only, preset `fuzz`, run by tools/fuzz) each becomes
# a libFuzzer executable <name>_fuzz. With BUILD_TESTING each becomes <name>_replay, the same
# target with a plain main (replay_main.cpp) that the ordinary GCC build runs as the ctest test
# fuzz.<name> over the committed seeds (corpus/<name>/), the assets of that kind and every
# minimised crasher (regressions/<name>/), so CI replays them without clang.
add_library(teleopsim_fuzz_scratch STATIC fuzz_scratch.cpp)
target_link_libraries(teleopsim_fuzz_scratch PUBLIC teleopsim_options)

# teleopsim_add_fuzz_target(<name> LIBS <targets>... [ASSETS <dir>...])
function(teleopsim_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBS;ASSETS" ${ARGN})
  set(libs teleopsim_options teleopsim_fuzz_scratch ${ARG_LIBS})
  if(TELEOPSIM_BUILD_FUZZERS)
    add_executable(${name}_fuzz ${name}_fuzz.cpp)
    target_link_libraries(${name}_fuzz PRIVATE ${libs})
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  endif()
  if(BUILD_TESTING)
    add_executable(${name}_replay ${name}_fuzz.cpp replay_main.cpp)
    target_link_libraries(${name}_replay PRIVATE ${libs})
    set(dirs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    foreach(dir ${ARG_ASSETS})
      list(APPEND dirs ${CMAKE_SOURCE_DIR}/assets/${dir})
    endforeach()
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      list(APPEND dirs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    add_test(NAME fuzz.${name} COMMAND ${name}_replay ${dirs})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz)
  endif()
endfunction()

teleopsim_add_fuzz_target(config LIBS teleopsim_config ASSETS scenarios)
teleopsim_add_fuzz_target(vehicle LIBS teleopsim_config ASSETS vehicles)
teleopsim_add_fuzz_target(track LIBS teleopsim_physics ASSETS tracks)
teleopsim_add_fuzz_target(delay_trace LIBS teleopsim_control)
teleopsim_add_fuzz_target(timeseries LIBS teleopsim_io)
teleopsim_add_fuzz_target(nmpc LIBS teleopsim_io)
teleopsim_add_fuzz_target(human_input LIBS teleopsim_io)
teleopsim_add_fuzz_target(run_summary LIBS teleopsim_io)
