indisim_add_test(NAME dispatcher_test LABEL unit
  SOURCES dispatcher_test.cpp
  LIBS indisim_dds)
