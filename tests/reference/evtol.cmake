# Seed 004 sections 4.1 and 4.4 on the eVTOL: 5 in-process runs of 15 to 50 s.
indisim_add_test(NAME evtol_reference_test LABEL reference TIMEOUT 300
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/evtol_reference_test.cpp
  LIBS yaml-cpp)
