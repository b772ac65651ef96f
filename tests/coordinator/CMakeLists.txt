# The search against exhaustive enumeration, on a synthetic simulator: links no physics engine.
sda_add_test(coordinator_test
  SOURCES search/planner_test.cc search/pile_merge_test.cc search/speculation_test.cc search/job_book_test.cc
    search/similarity_cache_test.cc
  LIBS sda::coordinator_search sda::worker_synthetic
  LABELS coordinator fast)

sda_add_test(coordinator_simbody_test
  SOURCES search/planner_simbody_test.cc
  LIBS sda::coordinator_search sda::worker_simbody
  LABELS coordinator simbody)

sda_add_test(farm_test
  SOURCES farm/zmq_dispatcher_test.cc farm/farm_process_test.cc farm/farm_watch_test.cc farm/hostile_input_test.cc farm/log_replay_test.cc
  LIBS sda::coordinator_farm sda::worker_farm sda::worker_engines sda::worker_simbody sda::worker_synthetic
  LABELS coordinator farm fast)

# The statistics of sda benchmark's tables, and the text and JSON pieces every report shares.
sda_add_test(report_test
  SOURCES report/bootstrap_test.cc report/benchmark_merge_test.cc report/benchmark_results_test.cc report/text_format_test.cc report/report_json_test.cc
  LIBS sda::coordinator_report
  LABELS coordinator fast)

# The policies' choices: rules of thumb on a paper scene, greedy and the search on the synthetic simulator.
sda_add_test(policy_test
  SOURCES policy/policy_test.cc
  LIBS sda::coordinator_policy sda::worker_synthetic
  LABELS coordinator fast)

# Closed-loop execution in a real MuJoCo world, and the harder scenes planned there.
sda_add_test(closed_loop_test
  SOURCES execute/closed_loop_test.cc execute/harder_scenes_test.cc
  LIBS sda::coordinator_execute sda::coordinator_report sda::worker_engines
  LABELS coordinator)
