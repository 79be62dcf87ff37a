include(disturbances.cmake)
include(integrator.cmake)
indisim_add_test(NAME plant_node_test LABEL unit
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/plant_node_test.cpp
  LIBS indisim_plant_node indisim_orchestrator)
indisim_add_test(NAME plant_registry_test LABEL unit
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/plant_registry_test.cpp
  LIBS indisim_plant)
indisim_add_test(NAME plant_runner_test LABEL unit
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/plant_runner_test.cpp
  LIBS indisim_plant)
indisim_add_vehicle_subdirectories(OPTIONAL)
