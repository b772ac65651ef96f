// Smoke test: assimp reads STL, OBJ and PLY files from tests/data through common/scene/mesh_file.h.
#include <gtest/gtest.h>

#include "common/scene/mesh_file.h"

namespace sda {
namespace {

class AssimpSmoke : public ::testing::TestWithParam<const char*> {};

TEST_P(AssimpSmoke, ReadsTheUnitCube) {
  const TriangleMesh mesh = load_mesh_file(std::string(SDA_TEST_DATA_DIR) + "/" + GetParam(), 1.0);
  EXPECT_EQ(mesh.triangles.size(), 12u);        // 6 faces × 2 triangles
  EXPECT_EQ(mesh.vertices.size(), 8u);          // identical vertices joined (STL repeats them per facet)
  EXPECT_NEAR(signed_volume(mesh), 1.0, 1e-6);  // side 1 m, outward winding
  EXPECT_EQ(count_open_edges(mesh), 0);
}

INSTANTIATE_TEST_SUITE_P(Formats, AssimpSmoke, ::testing::Values("unit_cube.stl", "unit_cube.obj", "unit_cube.ply"));

TEST(AssimpSmokeScale, ScaleMultipliesCoordinates) {
  const TriangleMesh mesh = load_mesh_file(std::string(SDA_TEST_DATA_DIR) + "/unit_cube.obj", 0.1);
  EXPECT_NEAR(signed_volume(mesh), 1e-3, 1e-9);  // volume scales with the cube of the scale
}

}  // namespace
}  // namespace sda
