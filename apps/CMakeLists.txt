add_subdirectory(cli)
add_subdirectory(sda)
add_subdirectory(sda-coordinator)
add_subdirectory(sda-worker)
add_subdirectory(python)  # import sdafarm
