cmake_minimum_required(VERSION 3.22)
project(indisim VERSION 0.1.0 LANGUAGES CXX C)

# Reproducible numbers (the same build, scenario and seed give bit-identical results in every
# deployment, docs/reference/README.md "Conventions"): no FMA contraction, no fast-math, no
# -march=native.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-fast-math)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# The fuzzing build (scripts/fuzz, docs/reliability.md "Malformed input"): clang with every
# library instrumented for libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer, in a build
# directory of its own; only the fuzz targets of tests/fuzz/ and what they link are built there.
option(INDISIM_FUZZ "Instrument for libFuzzer, ASan and UBSan and add the fuzz targets (clang)" OFF)
if(INDISIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "INDISIM_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++): libFuzzer is clang's")
  endif()
  # An undefined behaviour stops the input like a crash, so that the fuzzer keeps it.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# The sanitizer build (scripts/test --sanitize, docs/reliability.md "The suite under ASan and
# UBSan"): every target with AddressSanitizer and UndefinedBehaviorSanitizer, in a build directory
# of its own. Any undefined behaviour aborts the process, so a test (or the indisim child it
# spawned) fails instead of printing a report nobody reads. -O1 (after the build type's -O2, so it
# wins) keeps ASan's stack traces exact at little cost in speed, -g1 gives them file and line.
option(INDISIM_SANITIZE "Build every target with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(INDISIM_SANITIZE)
  if(INDISIM_FUZZ)
    message(FATAL_ERROR "INDISIM_SANITIZE and INDISIM_FUZZ are separate builds: choose one")
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(OpenSSL 3 REQUIRED)
find_package(SUNDIALS REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Where the shipped configuration (profiles, QoS, scenarios) lives for this build tree.
set(INDISIM_CONFIG_DIR ${CMAKE_SOURCE_DIR}/config)

include_directories(${CMAKE_SOURCE_DIR})

# The vehicles, in the order plant.model lists them. A vehicle v has its folders vehicles/v/,
# plant/v/ and controller/v/ (each a CMakeLists.txt adding its sources to the component's library)
# and, where it has them, tests/vehicles/v/, tests/plant/v/ and tests/controller/v/. The generated
# vehicle_list.inc, one INDISIM_VEHICLE(v) line per name, is how the three registries
# (vehicles/vehicle_catalogue.cpp, plant/plant_factory.cpp, controller/controller_factory.cpp)
# join the vehicles' own lists. Adding a vehicle to the build is adding its name here.
set(INDISIM_VEHICLES linear citation missile bebop2 evtol)

set(vehicle_lines "")
foreach(vehicle IN LISTS INDISIM_VEHICLES)
  string(APPEND vehicle_lines "INDISIM_VEHICLE(${vehicle})\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/generated/vehicle_list.inc
     CONTENT "// Generated from INDISIM_VEHICLES (CMakeLists.txt).\n${vehicle_lines}" @ONLY)
include_directories(${CMAKE_BINARY_DIR}/generated)

# add_subdirectory(v) for every vehicle v; with OPTIONAL only where the folder exists (tests).
function(indisim_add_vehicle_subdirectories)
  cmake_parse_arguments(ARG "OPTIONAL" "" "" ${ARGN})
  foreach(vehicle IN LISTS INDISIM_VEHICLES)
    if(NOT ARG_OPTIONAL OR EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${vehicle}/CMakeLists.txt)
      add_subdirectory(${vehicle})
    endif()
  endforeach()
endfunction()

enable_testing()
include(cmake/IndisimData.cmake)

add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(vehicles)
add_subdirectory(command_path)
add_subdirectory(scenario)
add_subdirectory(plant)
add_subdirectory(sensors)
add_subdirectory(controller)
add_subdirectory(orchestrator)
add_subdirectory(tests)
# Built by scripts/bench (and scripts/bench_security), which name their targets; not by scripts/build
# or scripts/test, whose tests never run them.
add_subdirectory(bench EXCLUDE_FROM_ALL)
