# Seed 001 reference tests on the Bebop 2: closed-loop simulation without DDS (a few seconds), and
# one in-process `indisim run` proving that closed loop equals the co-simulation.
indisim_add_test(NAME bebop2_reference_test LABEL reference TIMEOUT 600
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/bebop2_reference_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bebop2_closed_loop_test.cpp
  LIBS indisim_orchestrator)
