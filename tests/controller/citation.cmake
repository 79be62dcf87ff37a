# Citation tests (issue 6): the seed 000 attitude-controller blocks and controllers.
indisim_add_test(NAME citation_control_test LABEL unit
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/citation_blocks_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/citation_controllers_test.cpp
  LIBS indisim_citation_control)
# Seed 003's Citation pitch-rate INDI (issue 5).
indisim_add_test(NAME pitch_rate_indi_test LABEL unit
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/pitch_rate_indi_test.cpp
  LIBS indisim_citation_control)
