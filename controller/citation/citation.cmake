# Seed 000 Citation attitude controllers indi, indi_plus, pid (issue 6) and seed 003's
# pitch_rate_indi (issue 5): indisim_citation_control.
add_library(indisim_citation_control STATIC
  ${CMAKE_CURRENT_LIST_DIR}/asdf_delay_identifier.cpp
  ${CMAKE_CURRENT_LIST_DIR}/attitude_outer_loop.cpp
  ${CMAKE_CURRENT_LIST_DIR}/citation_controllers.cpp
  ${CMAKE_CURRENT_LIST_DIR}/control_effectiveness.cpp
  ${CMAKE_CURRENT_LIST_DIR}/feedback_synchroniser.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hedged_reference_model.cpp
  ${CMAKE_CURRENT_LIST_DIR}/indi_attitude_controller.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pid_attitude_controller.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pid_block.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pitch_rate_indi.cpp
  ${CMAKE_CURRENT_LIST_DIR}/second_order_low_pass.cpp
)
target_link_libraries(indisim_citation_control PUBLIC indisim_common indisim_citation)
