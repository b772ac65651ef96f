# Every farm message, one struct per file, package `sda`. C++ is generated into the build tree.
# The same types serialise the ZeroMQ work-plane frames.
sda_add_lcmtypes(sda_lcmtypes PACKAGE sda TYPES
  bound_t
  cache_entry_t
  configuration_t
  costs_t
  heartbeat_t
  job_t
  outcome_t
  plan_summary_t
  pose_t
  progress_t
  scene_blob_t
  scene_file_t
  work_request_t
)
add_library(sda::lcmtypes ALIAS sda_lcmtypes)
