# The build fingerprint (build_info.hpp). The git commit lives in one generated file, rewritten by
# the always-run target below only when the commit changes, so a new commit recompiles that file
# alone; the version and build type are definitions of build_info.cpp alone.
set(git_commit_source ${CMAKE_BINARY_DIR}/generated/git_commit.cpp)
add_custom_target(indisim_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${git_commit_source}
          -P ${CMAKE_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${git_commit_source}
  VERBATIM)
add_library(indisim_build_info STATIC build_info.cpp ${git_commit_source})
add_dependencies(indisim_build_info indisim_git_commit)
target_compile_definitions(indisim_build_info PRIVATE INDISIM_VERSION="${PROJECT_VERSION}"
                           INDISIM_BUILD_TYPE="$<CONFIG>")
target_link_libraries(indisim_build_info PRIVATE fastrtps SUNDIALS::cvode_shared)

# The wiring of every component for validation: what loads and checks a scenario without DDS
# (the fuzz targets of tests/fuzz/ link it alone).
add_library(indisim_component_builders STATIC component_builders.cpp)
target_link_libraries(indisim_component_builders PUBLIC
  indisim_scenario indisim_plant indisim_sensors indisim_controller)

# The orchestrator: row assembly and scoring, traces, the
# run watchdog, the orchestrator node, the run driver, and the CLI that only parses options.
add_library(indisim_orchestrator STATIC
  node/orchestrator_node.cpp
  in_process_components.cpp
  node_driver.cpp
  process_supervisor.cpp
  row_assembler.cpp
  run_driver.cpp
  run_result.cpp
  run_watchdog.cpp
  swap_client.cpp
  trace_writer.cpp
)
target_link_libraries(indisim_orchestrator PUBLIC
  indisim_component_builders indisim_scenario indisim_plant_node indisim_sensors_node indisim_controller_node indisim_dds
  indisim_build_info spdlog::spdlog)

add_subdirectory(analysis)
add_subdirectory(batch)

# `indisim analyze`: the stability tools' command line.
add_library(indisim_analyze_command STATIC cli/analyze_command.cpp cli/python_script.cpp)
target_link_libraries(indisim_analyze_command PUBLIC indisim_analysis CLI11::CLI11)

add_executable(indisim
  cli/batch_cluster_command.cpp
  cli/batch_command.cpp
  cli/echo_command.cpp
  cli/keys_command.cpp
  cli/main.cpp
  cli/node_command.cpp
  cli/plot_command.cpp
  cli/pki_command.cpp
  cli/report_command.cpp
  cli/run_command.cpp
  cli/swap_command.cpp
)
target_link_libraries(indisim PRIVATE
  indisim_orchestrator indisim_analyze_command indisim_batch CLI11::CLI11 spdlog::spdlog)
# The executable exports the code of the controller SDK's headers, which the controller plug-ins it
# loads use (controller/CMakeLists.txt, docs/PLUGINS.md), and only that.
set(sdk_symbols ${CMAKE_SOURCE_DIR}/controller/sdk_symbols.list)
target_link_options(indisim PRIVATE "LINKER:--dynamic-list=${sdk_symbols}")
set_target_properties(indisim PROPERTIES LINK_DEPENDS ${sdk_symbols})
install(TARGETS indisim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The scripts and profiles it finds next to itself (cmake/IndisimData.cmake).
add_dependencies(indisim indisim_data)
