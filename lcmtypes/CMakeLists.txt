# Every farm message, one struct per file, package `sda`. C++ is generated into the build tree.
sda_add_lcmtypes(sda_lcmtypes PACKAGE sda TYPES
  heartbeat_t
)
add_library(sda::lcmtypes ALIAS sda_lcmtypes)
