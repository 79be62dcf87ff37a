# Benchmarks (never tests): `scripts/bench` runs them and prints the performance ratios it lists.
add_executable(indisim_dds_ping_pong dds_ping_pong.cpp)
target_link_libraries(indisim_dds_ping_pong PRIVATE indisim_idl fastrtps fastcdr Threads::Threads)

add_executable(indisim_components_bench components_bench.cpp)
target_compile_definitions(indisim_components_bench PRIVATE INDISIM_CONFIG_DIR="${INDISIM_CONFIG_DIR}")
target_link_libraries(indisim_components_bench PRIVATE indisim_orchestrator benchmark::benchmark)

add_executable(indisim_allocation_bench allocation_bench.cpp)
target_link_libraries(indisim_allocation_bench PRIVATE indisim_allocation benchmark::benchmark)
