add_subdirectory(sda)
