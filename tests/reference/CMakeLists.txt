# Seed reproduction tests (label reference): seed 000's Citation findings, proved with in-process runs
# of the indisim executable on config/scenarios/citation_3211.yaml (about 20 runs of ~1 s each).
indisim_add_test(NAME citation_reference_test LABEL reference TIMEOUT 600
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/citation_baseline_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/citation_phenomena_test.cpp
  LIBS yaml-cpp)
# Seed 003 section V on the Citation pitch-rate loop: 10 in-process runs of 16 s at 100 Hz and 6 at
# 10 kHz (about 5 s each).
indisim_add_test(NAME citation_pitch_rate_test LABEL reference TIMEOUT 300
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/citation_pitch_rate_test.cpp)
# Seed 000 Tables 3-5: one test per reproduced cell, all from the study's own table batches (108 runs of
# indisim batch on two in-process lanes), run once: one process.
indisim_add_test(NAME citation_tables_test LABEL reference SERIAL ONE_PROCESS TIMEOUT 1200
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/citation_tables_test.cpp
  LIBS yaml-cpp)
include(bebop2.cmake)
include(evtol.cmake)
