indisim_add_test(NAME evtol_controller_test LABEL unit
  SOURCES evtol_controller_test.cpp
  LIBS indisim_controller indisim_plant)
