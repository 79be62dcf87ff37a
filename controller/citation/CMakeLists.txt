# The Cessna Citation's controller types (seed 000 indi, indi_plus, pid; seed 003 pitch_rate_indi),
# their blocks and their list (citation_controllers.cpp).
target_sources(indisim_controller PRIVATE
  asdf_delay_identifier.cpp
  attitude_outer_loop.cpp
  citation_controllers.cpp
  control_effectiveness.cpp
  feedback_synchroniser.cpp
  hedged_reference_model.cpp
  indi_attitude_controller.cpp
  pid_attitude_controller.cpp
  pid_block.cpp
  pitch_rate_indi.cpp
)
