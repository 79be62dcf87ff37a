# End-to-end tests of the foundation (issues 2 and 3): they start the built indisim executable, so they
# run one at a time (SERIAL) under the label integration.
indisim_add_test(NAME integration_test LABEL integration SERIAL TIMEOUT 180
  SOURCES
    bad_config_test.cpp
    determinism_test.cpp
    exactness_test.cpp
    bebop2_test.cpp
    failure_test.cpp
    lockstep_test.cpp
  LIBS Eigen3::Eigen)
