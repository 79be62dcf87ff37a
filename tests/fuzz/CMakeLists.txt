# Malformed configuration input (docs/reliability.md "Malformed input"): fuzz_inputs drives one
# input through the CLI's entry points; the unit test replays every input in regressions/ (each
# found wrong once, by a fuzz target or by hand, and fixed, or a hostile case written by hand);
# with -DINDISIM_FUZZ=ON (clang, scripts/fuzz) the libFuzzer targets themselves.
add_library(indisim_fuzz_inputs STATIC fuzz_inputs.cpp)
target_link_libraries(indisim_fuzz_inputs PUBLIC indisim_batch_core)
add_library(indisim_fuzz_scenario_input STATIC scenario_input.cpp)
target_link_libraries(indisim_fuzz_scenario_input PUBLIC indisim_fuzz_inputs
  indisim_component_builders)

indisim_add_test(NAME fuzz_regression_test LABEL unit
  SOURCES fuzz_regression_test.cpp
  LIBS indisim_fuzz_scenario_input)
target_compile_definitions(fuzz_regression_test PRIVATE
  INDISIM_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/regressions")

if(INDISIM_FUZZ)
  foreach(fuzzer scenario_fuzzer batch_fuzzer)
    add_executable(${fuzzer} fuzzer.cpp)
    add_dependencies(${fuzzer} indisim_data)
    target_compile_definitions(${fuzzer} PRIVATE INDISIM_CONFIG_DIR="${INDISIM_CONFIG_DIR}")
    target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
  endforeach()
  target_link_libraries(scenario_fuzzer PRIVATE indisim_fuzz_scenario_input)
  target_link_libraries(batch_fuzzer PRIVATE indisim_fuzz_inputs)
  target_compile_definitions(batch_fuzzer PRIVATE INDISIM_FUZZ_BATCH)
endif()
