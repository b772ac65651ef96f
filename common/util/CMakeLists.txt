# Small helpers with no dependency. Carries the include roots for every sda target above it.
add_library(sda_common_util text_file.cc)
add_library(sda::common_util ALIAS sda_common_util)
target_include_directories(sda_common_util PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(sda_common_util PRIVATE sda::options)
