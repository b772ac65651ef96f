# The paper's four manipulation costs (§IV): pose shift, path length, swept volume, weighted.
add_library(sda_common_costs cost_kind.cc cost_tracker.cc costs.cc swept_volume.cc)
add_library(sda::common_costs ALIAS sda_common_costs)
target_link_libraries(sda_common_costs PUBLIC sda::common_geometry PRIVATE sda::options CGAL::CGAL)
