indisim_add_test(NAME batch_unit_test LABEL unit
  SOURCES
    batch_spec_test.cpp
    result_store_test.cpp
    shard_test.cpp
  LIBS indisim_batch_core)

indisim_add_test(NAME trace_writer_test LABEL unit
  SOURCES trace_writer_test.cpp
  LIBS indisim_orchestrator)
indisim_add_test(NAME orchestrator_node_test LABEL unit
  SOURCES
    keys_catalog_test.cpp
    orchestrator_node_test.cpp
  LIBS indisim_orchestrator)
indisim_add_test(NAME run_watchdog_test LABEL unit
  SOURCES run_watchdog_test.cpp
  LIBS indisim_orchestrator)
