# Batch integration tests: they start the built indisim executable, so they run one at a time.
indisim_add_test(NAME batch_integration_test LABEL integration SERIAL TIMEOUT 600
  SOURCES batch_test.cpp
  LIBS indisim_batch_core)
# Lanes on workers in other network namespaces (needs root; skips otherwise).
indisim_add_test(NAME batch_multihost_test LABEL integration SERIAL TIMEOUT 600
  SOURCES multihost_test.cpp
  LIBS indisim_batch_core)
# Shards of a batch and their merge: one fixture (a single-host batch and its three shards) shared
# by every test.
indisim_add_test(NAME batch_shard_test LABEL integration SERIAL ONE_PROCESS TIMEOUT 600
  SOURCES shard_test.cpp
  LIBS indisim_batch_core)
