# DDS helpers: checked entity creation, QoS profiles, the dispatcher, the component-node lifecycle, the
# translation of the run facts to and from their IDL samples. The only DDS code besides the nodes.
file(READ ${INDISIM_CONFIG_DIR}/qos.xml INDISIM_QOS_XML)
configure_file(qos_profiles.hpp.in ${CMAKE_BINARY_DIR}/generated/common/dds/qos_profiles.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${INDISIM_CONFIG_DIR}/qos.xml)

add_library(indisim_dds STATIC
  dispatcher.cpp
  local_delivery.cpp
  node_support.cpp
  participant.cpp
  run_messages.cpp
  security.cpp
)
target_include_directories(indisim_dds PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(indisim_dds PUBLIC indisim_common indisim_idl fastrtps fastcdr OpenSSL::Crypto spdlog::spdlog Threads::Threads)
