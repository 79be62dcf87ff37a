# Plant integrator tests (CVODE, Dormand-Prince and the exact method against the closed-form linear
# solution; Dormand-Prince against ARKODE's ERKStep)
indisim_add_test(NAME integrator_test LABEL unit
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/integrator_test.cpp
  LIBS indisim_plant SUNDIALS::arkode_shared)
