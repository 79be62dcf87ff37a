# End-to-end tests of runs, failures, configuration errors and lockstep: they start the built indisim
# executable, so they run one at a time (SERIAL) under the label integration.
indisim_add_test(NAME integration_test LABEL integration SERIAL TIMEOUT 180
  SOURCES
    bad_config_test.cpp
    determinism_test.cpp
    exactness_test.cpp
    bebop2_test.cpp
    failure_test.cpp
    lockstep_test.cpp
    evtol_integration_test.cpp
  LIBS Eigen3::Eigen)
# A test program with its own participant writing into a run's partition (isolation counters).
indisim_add_test(NAME foreign_sample_test LABEL integration SERIAL TIMEOUT 180
  SOURCES foreign_sample_test.cpp
  LIBS indisim_dds)
# Hardening against faults and bad input (exit codes, damaged stores, unwritable outputs, leaks).
indisim_add_test(NAME hardening_test LABEL integration SERIAL TIMEOUT 300
  SOURCES hardening_test.cpp)
