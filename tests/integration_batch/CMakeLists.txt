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
# A real single-node Slurm cluster (needs root and the Debian packages slurm-wlm and munge; skips
# otherwise, saying why).
indisim_add_test(NAME batch_slurm_test LABEL integration SERIAL TIMEOUT 600
  SOURCES slurm_test.cpp
  LIBS indisim_batch_core)
