# Google Benchmark targets: built, never run as tests. Figures go to the README.
add_executable(swept_volume_benchmark swept_volume_benchmark.cc)
target_link_libraries(swept_volume_benchmark PRIVATE sda::options sda::common_costs sda::common_scene benchmark::benchmark)

add_executable(simulation_benchmark simulation_benchmark.cc)
target_link_libraries(simulation_benchmark PRIVATE sda::options sda::worker_engines benchmark::benchmark)

add_executable(farm_benchmark farm_benchmark.cc)
target_link_libraries(farm_benchmark PRIVATE sda::options sda::coordinator_farm)

add_executable(parallelism_benchmark parallelism_benchmark.cc)
target_link_libraries(parallelism_benchmark PRIVATE sda::options sda::common_farm sda::worker_engines sda::worker_synthetic
                      sda::coordinator_search)

# Not Google Benchmark: one line of figures per settings (scripts/bench-contact).
add_executable(contact_sweep contact_sweep.cc)
target_link_libraries(contact_sweep PRIVATE sda::options sda::worker_engines Boost::program_options)
