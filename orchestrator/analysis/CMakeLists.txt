# Stability analysis library: exact sampled-data loops, seed 003 delay margins, stability maps, and the
# stable/unstable classifier of co-simulation traces (its command line: orchestrator/cli/analyze_command).
# Plain C++ and Eigen, no DDS.
add_library(indisim_analysis STATIC
  delay_margin.cpp
  sampled_loop.cpp
  stability_map.cpp
  trace_classifier.cpp
)
target_link_libraries(indisim_analysis PUBLIC indisim_common Eigen3::Eigen)
