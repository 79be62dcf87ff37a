# Plant integrator tests (CVODE and ARKODE against the closed-form linear solution)
indisim_add_test(NAME integrator_test LABEL unit
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/integrator_test.cpp
  LIBS indisim_plant)
