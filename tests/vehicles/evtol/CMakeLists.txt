indisim_add_test(NAME evtol_params_test LABEL unit
  SOURCES evtol_params_test.cpp
  LIBS indisim_vehicles)
