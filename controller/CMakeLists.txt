# Controllers: plain C++ and Eigen, no DDS. Each controller type implements controller.hpp and is
# registered in its vehicle folder's list (controller_registry.hpp); controller/indi/ holds the INDI
# pieces they share, controller/allocation/ the control allocation strategies, and controller/ itself
# the blocks any controller may use (first- and second-order low-pass filters, Riccati solver,
# attitude complementary filter).
add_library(indisim_controller STATIC
  complementary_filter.cpp
  controller_factory.cpp
  plugin_loader.cpp
  riccati.cpp
  second_order_low_pass.cpp
)
add_subdirectory(allocation)
target_link_libraries(indisim_controller PUBLIC indisim_common indisim_vehicles indisim_allocation
  ${CMAKE_DL_LIBS})
indisim_add_vehicle_subdirectories()

add_subdirectory(node)

# The controller SDK, for controllers built outside this project as plug-ins (controller/plugin.hpp,
# docs/PLUGINS.md): the headers of the interface and its parameter reader, installed under
# include/indisim/. It has no library of its own: a plug-in takes the code behind the headers
# (ParamReader, SignalLayout) from the indisim executable that loads it, which exports exactly those
# symbols (sdk_symbols.list), so both sides run one copy. The options that make a plug-in's numbers bit-identical to the same
# code built in (the top-level CMakeLists.txt) are interface options, so a plug-in gets them
# whatever its own build sets.
add_library(indisim_controller_sdk INTERFACE)
add_library(indisim::controller_sdk ALIAS indisim_controller_sdk)
set_target_properties(indisim_controller_sdk PROPERTIES EXPORT_NAME controller_sdk)
target_compile_features(indisim_controller_sdk INTERFACE cxx_std_20)
target_compile_options(indisim_controller_sdk INTERFACE -ffp-contract=off -fno-fast-math)
target_include_directories(indisim_controller_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/indisim>)
target_link_libraries(indisim_controller_sdk INTERFACE Eigen3::Eigen yaml-cpp)
foreach(header
    common/config.hpp
    common/signals.hpp
    common/time.hpp
    controller/controller.hpp
    controller/controller_descriptor.hpp
    controller/plugin.hpp)
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES ${CMAKE_SOURCE_DIR}/${header}
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/indisim/${folder})
endforeach()
install(TARGETS indisim_controller_sdk EXPORT indisimTargets)
install(EXPORT indisimTargets NAMESPACE indisim::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/indisim)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/indisimConfig.cmake.in
  ${CMAKE_BINARY_DIR}/generated/indisimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/indisim
  PATH_VARS CMAKE_INSTALL_BINDIR)
# 0.x: a new minor version may change the interface.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/generated/indisimConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/generated/indisimConfig.cmake
              ${CMAKE_BINARY_DIR}/generated/indisimConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/indisim)
