# End-to-end tests of runs, failures, configuration errors and lockstep: they start the built indisim
# executable, so they run one at a time (SERIAL) under the label integration.
indisim_add_test(NAME integration_test LABEL integration SERIAL TIMEOUT 180
  SOURCES
    bad_config_test.cpp
    cli_test.cpp
    determinism_test.cpp
    exactness_test.cpp
    bebop2_test.cpp
    failure_test.cpp
    lockstep_test.cpp
    evtol_integration_test.cpp
    plot_test.cpp
    plugin_test.cpp
    foreign_vendor_test.cpp
    timing_test.cpp
  LIBS Eigen3::Eigen yaml-cpp)
# Two libraries that are no usable controller plug-in (plugin_test.cpp): one without the
# registration, one registered for another ABI version.
add_library(plugin_no_registration MODULE plugin_fixtures/no_registration.cpp)
add_library(plugin_other_abi MODULE plugin_fixtures/other_abi.cpp)
target_link_libraries(plugin_other_abi PRIVATE indisim_controller_sdk)
add_dependencies(integration_test plugin_no_registration plugin_other_abi)
# The plug-in test installs this build tree and builds examples/controller_plugin against it.
target_compile_definitions(integration_test PRIVATE
  INDISIM_CMAKE="${CMAKE_COMMAND}"
  INDISIM_BUILD_DIR="${CMAKE_BINARY_DIR}"
  INDISIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  INDISIM_PLUGIN_NO_REGISTRATION="$<TARGET_FILE:plugin_no_registration>"
  INDISIM_PLUGIN_OTHER_ABI="$<TARGET_FILE:plugin_other_abi>")
# A test program with its own participant writing into a run's partition (isolation counters).
indisim_add_test(NAME foreign_sample_test LABEL integration SERIAL TIMEOUT 180
  SOURCES foreign_sample_test.cpp
  LIBS indisim_dds)
# Runs under DDS-Security against participants with flawed credentials, and flawed security
# directories; one process, so the PKI is made once.
indisim_add_test(NAME security_test LABEL integration SERIAL ONE_PROCESS TIMEOUT 300
  SOURCES security_test.cpp
  LIBS indisim_dds)
# Hardening against faults and bad input (exit codes, damaged stores, unwritable outputs, leaks).
indisim_add_test(NAME hardening_test LABEL integration SERIAL TIMEOUT 300
  SOURCES hardening_test.cpp)
