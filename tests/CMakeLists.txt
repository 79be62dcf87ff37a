include(GoogleTest)

# indisim_add_test(NAME <target> LABEL unit|integration|reference [SERIAL] [TIMEOUT s] SOURCES ... LIBS ...)
# One GoogleTest executable; each test case becomes one ctest test carrying the label. SERIAL: tests
# whose outcome depends on timing or on having /dev/shm to themselves (a deadline, a stalled or killed
# process, a count of leftover files) run one at a time (ctest RUN_SERIAL). Tests that only compare
# the numbers of their runs (reference tests, the stability co-simulation) run beside the others:
# every run has a session partition of its own, so runs at once never mix samples
# (Lockstep.SimultaneousInvocationsDoNotMixSamples), and they end normally, leaving nothing.
# ONE_PROCESS: one CTest entry that runs every test of the executable in one process (for tests that
# share an expensive fixture, such as a batch run once in SetUpTestSuite); otherwise one entry per
# test, discovered from the executable.
function(indisim_add_test)
  cmake_parse_arguments(ARG "SERIAL;ONE_PROCESS" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  # Under the sanitizers (INDISIM_SANITIZE) the tests run slower: ASan alone costs about 2x (its
  # documentation's typical figure), UBSan's checks and -O1 instead of -O2 add to it.
  if(INDISIM_SANITIZE)
    math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * 3")
  endif()
  set(serial_property)
  if(ARG_SERIAL)
    set(serial_property RUN_SERIAL TRUE)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  # Scenarios name sensor profiles that bin/../share/indisim/sensors holds (common/data_files.hpp).
  add_dependencies(${ARG_NAME} indisim_data)
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main Threads::Threads)
  target_compile_definitions(${ARG_NAME} PRIVATE
    INDISIM_CONFIG_DIR="${INDISIM_CONFIG_DIR}"
    INDISIM_BINARY="${CMAKE_BINARY_DIR}/bin/indisim")
  if(ARG_ONE_PROCESS)
    add_test(NAME ${ARG_NAME} COMMAND ${ARG_NAME} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(${ARG_NAME} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT}
      FIXTURES_REQUIRED shared_memory ${serial_property})
  else()
    gtest_discover_tests(${ARG_NAME}
      DISCOVERY_MODE PRE_TEST
      WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
      PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT} FIXTURES_REQUIRED shared_memory
        ${serial_property})
  endif()
endfunction()

# The suite leaves /dev/shm as it found it: a snapshot before the first test, and after the last
# one a check that, after one more invocation's start-up clean-up, no Fast DDS file appeared that no
# live process owns (scripts/check_shared_memory).
add_test(NAME shared_memory_snapshot
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/check_shared_memory snapshot
    ${CMAKE_BINARY_DIR}/shared_memory_before_tests.txt)
set_tests_properties(shared_memory_snapshot PROPERTIES FIXTURES_SETUP shared_memory)
add_test(NAME shared_memory_left_by_the_suite
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/check_shared_memory check
    ${CMAKE_BINARY_DIR}/shared_memory_before_tests.txt)
set_tests_properties(shared_memory_left_by_the_suite PROPERTIES FIXTURES_CLEANUP shared_memory
  ENVIRONMENT INDISIM=${CMAKE_BINARY_DIR}/bin/indisim)

add_subdirectory(architecture)
add_subdirectory(common)
add_subdirectory(vehicles)
add_subdirectory(command_path)
add_subdirectory(plant)
add_subdirectory(sensors)
add_subdirectory(controller)
add_subdirectory(orchestrator)
add_subdirectory(analysis)
add_subdirectory(integration)
add_subdirectory(integration_batch)
add_subdirectory(reference)
add_subdirectory(repository)
add_subdirectory(swap)
add_subdirectory(fuzz)
