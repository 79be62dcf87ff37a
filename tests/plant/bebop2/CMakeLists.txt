indisim_add_test(NAME bebop2_model_test LABEL unit
  SOURCES bebop2_model_test.cpp
  LIBS indisim_plant)
