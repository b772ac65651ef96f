// Tests common/scene/scene_limits.h as the loader applies it: every scene that crashed or hung a
// process in issue 14's fuzzing is refused with its key, or loads with the value it meant.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/scene/scene_error.h"
#include "common/scene/scene_limits.h"
#include "common/scene/scene_loader.h"

namespace sda {
namespace {

using ::testing::HasSubstr;

const std::string kFloor = "environment:\n  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}\n";
const std::string kWorkspace = "workspace: {min: [-1, -1, -0.1], max: [1, 1, 2]}\n";
const std::string kAccess = "access: {direction: [-1, 0, 0]}\n";
const std::string kBox = "objects:\n  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [0, 0, 0.1]}}\n";

// A scene of one box on a floor, with one part replaced.
std::string scene(const std::string& environment, const std::string& workspace, const std::string& access,
                  const std::string& objects, const std::string& extra = "") {
  return "name: limits\n" + environment + workspace + access + objects + extra;
}

// A folder of its own per test, removed at the end.
class SceneLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("sda_scene_limits_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  Scene parse(const std::string& text) { return parse_scene(text, "limits.yaml", dir_); }
  std::string error_of(const std::string& text) {
    try {
      parse(text);
    } catch (const SceneError& e) {
      return e.what();
    }
    ADD_FAILURE() << "loaded although it should not have:\n" << text;
    return "";
  }
  void write(const std::string& name, const std::string& content) { std::ofstream(dir_ / name) << content; }
  std::string mesh_scene(const std::string& file) {
    return scene(
        kFloor, kWorkspace, kAccess,
        "objects:\n  - {name: m, mesh: {file: " + file + ", scale: 0.1}, mass: 1, pose: {xyz: [0, 0, 0.5]}}\n");
  }

  std::filesystem::path dir_;
};

TEST_F(SceneLimits, AHundredMetreBoxIsRefusedNotAnOverflowInTheHull) {
  // It aborted scene check: the exact convex hull refuses spans over 64 m by throwing.
  EXPECT_THAT(
      error_of(scene(kFloor, kWorkspace, kAccess,
                     "objects:\n  - {name: a, box: {size: [100, 0.2, 0.2]}, mass: 1, pose: {xyz: [0, 0, 0.1]}}\n")),
      HasSubstr("objects[0].box.size[0]: must be in [0.001, 10] m (got 100)"));
}

TEST_F(SceneLimits, AGripperEdgeOf1e300IsRefused) {
  // It corrupted the heap in SimTK's OrientedBoundingBox; scene check accepted it.
  EXPECT_THAT(error_of(scene(kFloor, kWorkspace, kAccess, kBox, "gripper: {box: {size: [1e300, 0.2, 0.02]}}\n")),
              HasSubstr("gripper.box.size[0]: must be in [0.001, 10] m (got 1e300)"));
}

TEST_F(SceneLimits, AGripperTooSlowToFinishIsRefused) {
  // 1 µm/s: nothing capped the simulated time, and a removal ran for ever.
  EXPECT_THAT(error_of(scene(kFloor, kWorkspace, kAccess, kBox, "gripper: {speed: 1e-6}\n")),
              HasSubstr("gripper.speed: must be in [0.02, 5] m/s (got 1e-6)"));
}

TEST_F(SceneLimits, AnEndlessWorkspaceIsRefused) {
  // Extraction runs to 5 cm beyond the workspace: ±1e300 never got there.
  EXPECT_THAT(error_of(scene(kFloor, "workspace: {min: [-1e300, -1, -0.1], max: [1e300, 1, 2]}\n", kAccess, kBox)),
              HasSubstr("workspace.min[0]: must be in [-100, 100] m (got -1e300)"));
  EXPECT_THAT(error_of(scene(kFloor, "workspace: {min: [-30, -1, -0.1], max: [30, 1, 2]}\n", kAccess, kBox)),
              HasSubstr("workspace: must be at most 50 m across on every axis"));
}

TEST_F(SceneLimits, HugeDirectionsAreNormalisedWithoutOverflow) {
  // |(-1e300, -1e300, 0)| overflows to inf, and the direction became (0, 0, 0): the removal
  // never left the workspace. Scaled first, it is (-1, -1, 0)/√2, as meant; the same for a
  // plane's normal and a quaternion.
  const Scene s = parse(scene("environment:\n  - {name: floor, plane: {normal: [0, 0, 1e300], offset: 0}}\n",
                              kWorkspace, "access: {direction: [-1e300, -1e300, 0]}\n",
                              "objects:\n  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [0, 0, 0.1], "
                              "quat_wxyz: [1e300, 0, 0, 0]}}\n"));
  EXPECT_TRUE(s.access.direction.isApprox(Eigen::Vector3d(-1, -1, 0) / std::sqrt(2.0), 1e-15))
      << s.access.direction.transpose();
  EXPECT_TRUE(std::get<PlaneShape>(s.environment[0].geometry).normal.isApprox(Eigen::Vector3d::UnitZ(), 1e-15));
  EXPECT_TRUE(s.objects[0].pose.orientation.isApprox(Eigen::Quaterniond::Identity(), 1e-15));
}

TEST_F(SceneLimits, AMeshVertexThatIsNotFiniteIsRefused) {
  // "v inf 0.5 0.5" reached CGAL's exact hull, and GMP raised SIGFPE.
  write("inf.obj", "v inf 0.5 0.5\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n");
  EXPECT_THAT(error_of(mesh_scene("inf.obj")), HasSubstr("has a vertex that is not finite"));
}

TEST_F(SceneLimits, APlyHeaderClaimingTwoBillionVerticesIsRefusedBeforeAssimpReadsIt) {
  // 242 bytes that drove assimp to 18.5 GB of memory, reserving for 2e9 vertices.
  write("huge.ply",
        "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n");
  EXPECT_THAT(error_of(mesh_scene("huge.ply")), HasSubstr("claims 2000000000 vertex elements in"));
  write("words.ply", "ply\nformat ascii 1.0\nelement vertex -4\nend_header\n");
  EXPECT_THAT(error_of(mesh_scene("words.ply")), HasSubstr("with count '-4'"));
}

TEST_F(SceneLimits, ATruncatedPlyOrAFaceOfTwoVerticesIsRefusedBeforeAssimpAbortsOnIt) {
  // Found by tests/fuzz/fuzz_scene: Debian's assimp asserts in its triangulation, and the
  // process aborts, on a PLY cut short after two vertices.
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  write("cut.ply", header + "0 0 0\n1 0 0\n-0.");
  EXPECT_THAT(error_of(mesh_scene("cut.ply")), HasSubstr("ends, or is not a number, at vertex 2's y"));
  write("two.ply", header + vertices + "3 0 2 1\n2 0 1\n3 0 3 2\n3 1 2 3\n");
  EXPECT_THAT(error_of(mesh_scene("two.ply")), HasSubstr("has 2 items in face 1's vertex_indices"));
  write("far.ply", header + vertices + "3 0 2 1\n3 0 1 9\n3 0 3 2\n3 1 2 3\n");
  EXPECT_THAT(error_of(mesh_scene("far.ply")), HasSubstr("has a face 1 naming vertex 9 of 4"));
  // No elements at all, and bytes after the header: assimp never returned (libFuzzer's timeout).
  write("none.ply",
        "ply\nformat ascii 1.0\nend_header\n\xff\xfe"
        "5 -0.5\n3 0 2 3\n");
  EXPECT_THAT(error_of(mesh_scene("none.ply")), HasSubstr("declares no vertices or no faces"));
  // Faces whose list property is misspelt, so that they have none: the same hang.
  std::string misspelt = header;
  misspelt.replace(misspelt.find("property list"), 8, "prop'erty");
  write("misspelt.ply", misspelt + vertices + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  EXPECT_THAT(error_of(mesh_scene("misspelt.ply")), HasSubstr("unknown PLY header line 'prop'erty"));
  // The same tetrahedron whole loads: 1/6 of the 0.1 m cube it spans.
  write("whole.ply", header + vertices + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  EXPECT_NEAR(volume(parse(mesh_scene("whole.ply")).objects[0].shape), 0.001 / 6, 1e-12);
}

TEST_F(SceneLimits, MeshFilesPastTheSizeCapOrOfOtherFormatsAreRefused) {
  {
    std::ofstream big(dir_ / "big.stl", std::ios::binary);
    big.seekp(static_cast<std::streamoff>(kMaxMeshFileBytes));  // a sparse file: nothing written
    big.put('\0');
  }
  EXPECT_THAT(error_of(mesh_scene("big.stl")), HasSubstr("bytes, more than 67108864"));
  write("part.blend", "BLENDER");
  EXPECT_THAT(error_of(mesh_scene("part.blend")), HasSubstr("is not .obj, .stl or .ply"));
}

TEST_F(SceneLimits, OtherValuesOutOfTheirRange) {
  EXPECT_THAT(error_of(scene(kFloor, kWorkspace, kAccess,
                             "objects:\n  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [1e300, 0, "
                             "0.1]}}\n")),
              HasSubstr("objects[0].pose.xyz[0]: must be in [-100, 100] m"));
  EXPECT_THAT(error_of(scene(kFloor, kWorkspace, kAccess, kBox, "planner: {weights: [1, 1, 1e300, 1, 1, 1]}\n")),
              HasSubstr("planner.weights: each weight must be in [0, 1000]"));
  EXPECT_THAT(error_of(scene(kFloor, kWorkspace, kAccess,
                             "objects:\n  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: 1, friction: 1e9, pose: "
                             "{xyz: [0, 0, 0.1]}}\n")),
              HasSubstr("objects[0].friction: must be in [0, 10]"));
  EXPECT_THAT(error_of(scene("environment:\n  - {name: floor, plane: {normal: [0, 0, 1], offset: 1e300}}\n", kWorkspace,
                             kAccess, kBox)),
              HasSubstr("environment[0].plane.offset: must be in [-100, 100] m"));
  // A mesh scaled past the largest object is refused by its extent: 1 m × 1e4 = 10 km.
  EXPECT_THAT(error_of(scene(kFloor, kWorkspace, kAccess,
                             "objects:\n  - {name: m, mesh: {file: " + std::string(SDA_TEST_DATA_DIR) +
                                 "/unit_cube.obj, scale: 10000}, mass: 1, pose: {xyz: [0, 0, 0.5]}}\n")),
              HasSubstr("m across at scale"));
}

}  // namespace
}  // namespace sda
