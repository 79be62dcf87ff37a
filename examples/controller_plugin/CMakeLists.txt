# A controller plug-in for indisim, built outside the indisim source tree (docs/PLUGINS.md):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<indisim install prefix>
#   cmake --build build
# makes build/libseed000_indi.so, which linear_siso_plugin.yaml flies.
cmake_minimum_required(VERSION 3.22)
project(seed000_indi_plugin LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The controller SDK: its headers, and the compile options that keep the plug-in's numbers
# bit-identical to the same law built into indisim.
find_package(indisim 0.1 REQUIRED)

# MODULE: a library indisim loads at run time (dlopen), never one a program links against.
add_library(seed000_indi MODULE seed000_indi.cpp)
target_link_libraries(seed000_indi PRIVATE indisim::controller_sdk)
