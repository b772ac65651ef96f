# Poses, triangle meshes, convex hulls and their overlap (CGAL, PRIVATE).
add_library(sda_common_geometry convex_hull.cc convex_overlap.cc pose.cc triangle_mesh.cc)
add_library(sda::common_geometry ALIAS sda_common_geometry)
target_link_libraries(sda_common_geometry PUBLIC sda::common_util Eigen3::Eigen PRIVATE sda::options CGAL::CGAL)
