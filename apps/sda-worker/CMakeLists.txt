add_executable(sda-worker main.cc)
target_link_libraries(sda-worker PRIVATE sda::options sda::cli_command sda::cli_loopback sda::worker_farm sda::worker_engines sda::worker_synthetic Boost::program_options)
