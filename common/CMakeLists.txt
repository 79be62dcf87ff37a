# Time, configuration and signal vocabulary: plain C++, no DDS.
add_library(indisim_common STATIC
  busy_time.cpp
  config.cpp
  data_files.cpp
  names.cpp
  output_file.cpp
  random.cpp
  run_facts.cpp
  signals.cpp
  swap_schedule.cpp
  time.cpp
)
target_link_libraries(indisim_common PUBLIC Eigen3::Eigen yaml-cpp)

add_subdirectory(dds)
