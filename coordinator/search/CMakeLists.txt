# The planner: tree expansion, branch-and-bound, the similarity cache. Any Simulator through a
# JobDispatcher; no physics engine.
add_library(sda_coordinator_search branch_and_bound.cc heuristic_orders.cc job_book.cc pile_merge.cc planner.cc search_record.cc
            search_statistics.cc similarity_cache.cc speculation.cc)
add_library(sda::coordinator_search ALIAS sda_coordinator_search)
target_link_libraries(sda_coordinator_search PUBLIC sda::common_search PRIVATE sda::options)
