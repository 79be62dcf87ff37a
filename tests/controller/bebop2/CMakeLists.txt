indisim_add_test(NAME bebop2_controllers_test LABEL unit
  SOURCES bebop2_controllers_test.cpp
  LIBS indisim_controller indisim_plant)
