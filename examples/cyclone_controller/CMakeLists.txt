# A controller process for indisim written in C against Eclipse Cyclone DDS (Debian packages
# cyclonedds-dev and cyclonedds-tools): it joins a running co-simulation over the wire protocol of
# docs/PROTOCOL.md, takes over by a swap and flies the seed 000 linear INDI law. Also a subscriber
# that prints the truth frames of a running run. Standalone: it uses nothing of indisim's build but
# the IDL files, compiled by Cyclone's idlc.
#
#   cmake -S examples/cyclone_controller -B build-cyclone && cmake --build build-cyclone
cmake_minimum_required(VERSION 3.16)
project(indisim_cyclone_controller LANGUAGES C)

set(INDISIM_IDL_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../idl" CACHE PATH "indisim's idl/ directory")

find_package(CycloneDDS 0.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)

# The types a controller and a truth subscriber use, and the ones they include. Final
# extensibility, as fastddsgen treats the unannotated IDL types, so both vendors agree on XCDR1.
set(types ActuatorCommand ActuatorCommands ComponentStatus ConfigBlock MeasurementFrame
          MeasurementFrames RunControl RunFacts ScheduledSwap Signal SwapDecision SwapRequest
          TruthFrame TruthFrames)
set(idl_files)
foreach(type ${types})
  list(APPEND idl_files "${INDISIM_IDL_DIR}/${type}.idl")
endforeach()
idlc_generate(TARGET indisim_types FILES ${idl_files} INCLUDES "${INDISIM_IDL_DIR}"
              DEFAULT_EXTENSIBILITY final)

# The law in C with the operation order of the C++ one and no contraction into fused
# multiply-adds, so that the commands are the same bits.
add_compile_options(-Wall -Wextra -ffp-contract=off)

# The generated types are compiled once, into this library (idlc_generate's target hands its
# sources to every target that uses it).
add_library(indisim_wire STATIC indisim_wire.c flat_yaml.c)
target_link_libraries(indisim_wire PRIVATE indisim_types PUBLIC CycloneDDS::ddsc PkgConfig::YAML)
target_include_directories(indisim_wire PUBLIC "${CMAKE_CURRENT_BINARY_DIR}")

add_executable(cyclone_controller cyclone_controller.c linear_indi.c)
target_link_libraries(cyclone_controller PRIVATE indisim_wire)

add_executable(cyclone_truth_frames cyclone_truth_frames.c)
target_link_libraries(cyclone_truth_frames PRIVATE indisim_wire)
