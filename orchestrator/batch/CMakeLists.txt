# Batches: batch files, the result store, reports (plain C++ and SQLite) and lanes (DDS, child processes).
add_library(indisim_batch_core STATIC
  batch_spec.cpp
  progress.cpp
  report.cpp
  result_store.cpp
  shard.cpp
  shard_merge.cpp
  slurm_job.cpp
)
target_link_libraries(indisim_batch_core PUBLIC indisim_common SQLite::SQLite3 yaml-cpp)

add_library(indisim_batch STATIC
  batch_driver.cpp
  in_process_lane.cpp
  lane.cpp
  run_resolution.cpp
  worker.cpp
  worker_pool.cpp
)
target_link_libraries(indisim_batch PUBLIC indisim_batch_core indisim_orchestrator)
