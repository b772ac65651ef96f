add_executable(sda-coordinator main.cc)
target_link_libraries(sda-coordinator PRIVATE sda::options sda::cli sda::coordinator sda::worker sda::wire)
