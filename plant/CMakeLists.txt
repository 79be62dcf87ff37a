# The plant: the model interface and registry, the integrator (SUNDIALS CVODE, Dormand-Prince), the
# command path's place in a control period (plant_runner), disturbances, and each vehicle's model in
# plant/<v>/. Plain C++ and Eigen, no DDS.
add_library(indisim_disturbances STATIC disturbances.cpp)
target_link_libraries(indisim_disturbances PUBLIC indisim_common)

add_library(indisim_plant STATIC
  integrator.cpp
  plant_factory.cpp
  plant_runner.cpp
)
target_link_libraries(indisim_plant PUBLIC
  indisim_common indisim_vehicles indisim_command_path indisim_disturbances
  SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared)
indisim_add_vehicle_subdirectories()

add_subdirectory(node)
