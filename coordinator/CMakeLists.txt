# The coordinator: the search, what it reports, and its side of the farm.
add_subdirectory(search)  # tree expansion, branch-and-bound, the similarity cache
add_subdirectory(policy)  # what to remove next: the search, greedy and rules of thumb
add_subdirectory(execute) # closed-loop execution in a world simulation
add_subdirectory(report)  # JSON reports, the plan page, experiment tables
add_subdirectory(farm)    # the ZeroMQ dispatcher, the LCM control plane, log replay
