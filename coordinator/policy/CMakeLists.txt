# What a robot removes next: the search and the baselines it is measured against, and their
# rollouts. Any Simulator through a JobDispatcher; no physics engine.
add_library(sda_coordinator_policy policy.cc removals.cc rollout.cc)
add_library(sda::coordinator_policy ALIAS sda_coordinator_policy)
target_link_libraries(sda_coordinator_policy PUBLIC sda::coordinator_search PRIVATE sda::options)
