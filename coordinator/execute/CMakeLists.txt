# Closed-loop execution: a world simulation, noisy perceptions, a policy, realised damage.
add_library(sda_coordinator_execute closed_loop.cc)
add_library(sda::coordinator_execute ALIAS sda_coordinator_execute)
target_link_libraries(sda_coordinator_execute PUBLIC sda::coordinator_policy PRIVATE sda::options)
