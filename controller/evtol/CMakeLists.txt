# The seed 004 eVTOL's controller type (indi_ca) and its list.
target_sources(indisim_controller PRIVATE
  actuator_model.cpp
  command_generator.cpp
  evtol_controllers.cpp
  evtol_indi_controller.cpp
  thrust_vector.cpp
)
