# Scenario composition, references, validation (components injected) and run facts: plain C++, no
# DDS, on common/ alone, so that every component node can use it.
add_library(indisim_scenario STATIC
  composition.cpp
  reference.cpp
  scenario.cpp
)
target_link_libraries(indisim_scenario PUBLIC indisim_common)
