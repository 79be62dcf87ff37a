indisim_add_test(NAME evtol_model_test LABEL unit
  SOURCES evtol_model_test.cpp
  LIBS indisim_plant)
