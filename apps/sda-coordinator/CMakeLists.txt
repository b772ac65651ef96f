add_executable(sda-coordinator main.cc)
target_link_libraries(sda-coordinator PRIVATE sda::options sda::cli sda::coordinator_farm sda::coordinator_report sda::worker_engines)
