indisim_add_test(NAME controller_registry_test LABEL unit
  SOURCES controller_registry_test.cpp
  LIBS indisim_controller indisim_plant)
indisim_add_test(NAME indi_test LABEL unit
  SOURCES indi/indi_test.cpp
  LIBS indisim_common)
indisim_add_test(NAME allocation_test LABEL unit
  SOURCES allocation_test.cpp
  LIBS indisim_allocation)
indisim_add_vehicle_subdirectories(OPTIONAL)
