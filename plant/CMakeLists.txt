# Vehicle models, disturbances and the SUNDIALS integrator (CVODE, ARKODE): plain C++ and Eigen, no DDS.
add_library(indisim_disturbances STATIC disturbances.cpp)
target_link_libraries(indisim_disturbances PUBLIC indisim_common)

add_library(indisim_linear_model STATIC linear_model.cpp)
target_link_libraries(indisim_linear_model PUBLIC indisim_common)

include(citation/citation.cmake)
include(missile/missile.cmake)

add_library(indisim_plant STATIC
  integrator.cpp
  plant_factory.cpp
  plant_runner.cpp
)
target_link_libraries(indisim_plant PUBLIC
  indisim_common indisim_disturbances indisim_linear_model indisim_citation indisim_missile
  indisim_sensors SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared)

add_subdirectory(node)
