indisim_add_test(NAME bebop2_params_test LABEL unit
  SOURCES bebop2_params_test.cpp
  LIBS indisim_vehicles)
