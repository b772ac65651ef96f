# Programs the shell tests drive.
add_executable(lcm_flood lcm_flood.cc)
target_link_libraries(lcm_flood PRIVATE sda::options LCM::lcm)
