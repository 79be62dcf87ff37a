indisim_add_test(NAME dispatcher_test LABEL unit
  SOURCES dispatcher_test.cpp
  LIBS indisim_dds)
indisim_add_test(NAME component_node_test LABEL unit
  SOURCES component_node_test.cpp local_delivery_test.cpp names_test.cpp qos_memory_test.cpp
  LIBS indisim_dds)
