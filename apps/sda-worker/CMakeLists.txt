add_executable(sda-worker main.cc)
target_link_libraries(sda-worker PRIVATE sda::options sda::worker sda::wire Boost::program_options)
