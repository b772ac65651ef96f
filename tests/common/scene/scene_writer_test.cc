// Tests common/scene/scene_writer.h: a written scene reads back as it was, meshes included.
#include "common/scene/scene_writer.h"

#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"

namespace sda {
namespace {

Scene parse(const std::string& text) { return parse_scene(text, "inline.yaml", SDA_TEST_DATA_DIR); }

// corner_cube.obj has its origin at a corner: at scale 2 its centroid is 0.1 m along each axis
// from the file's origin. A scene's pose places the file's origin; the scene model keeps the
// centroid's pose, and the file written must place the file's origin again.
TEST(SceneWriter, AMeshWhoseOriginIsNotItsCentroidIsWrittenWhereItWasRead) {
  const Scene read = parse(R"(name: corner
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: block, mesh: {file: corner_cube.obj, scale: 2}, pose: {xyz: [0.5, 0.5, 0]}}
workspace: {min: [-1, -1, -0.1], max: [1, 1, 2]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: a, mesh: {file: corner_cube.obj, scale: 2}, mass: 1, pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 90]}}
)");
  // Turned 90° about z, the offset (0.1, 0.1, 0.1) becomes (−0.1, 0.1, 0.1).
  EXPECT_LT((read.objects[0].pose.position - Eigen::Vector3d(-0.1, 0.1, 0.1)).norm(), 1e-6);
  EXPECT_LT((read.environment[1].pose.position - Eigen::Vector3d(0.6, 0.6, 0.1)).norm(), 1e-6);

  const Scene again = parse(scene_yaml(read));
  EXPECT_LT((again.objects[0].pose.position - read.objects[0].pose.position).norm(), 1e-6);
  EXPECT_LT(again.objects[0].pose.orientation.angularDistance(read.objects[0].pose.orientation), 1e-6);
  EXPECT_LT((again.environment[1].pose.position - read.environment[1].pose.position).norm(), 1e-6);
}

TEST(SceneWriter, AMeshNamedAgainstOneFolderIsNamedAgainstTheFolderTheSceneIsWrittenTo) {
  // `sda scene settle in/scene.yaml -o elsewhere/out.yaml`: the mesh beside the input must still
  // be found from where the output goes.
  Scene scene = parse(R"(name: corner
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
workspace: {min: [-1, -1, -0.1], max: [1, 1, 2]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: a, mesh: {file: corner_cube.obj, scale: 2}, mass: 1, pose: {xyz: [0, 0, 0]}}
)");
  const std::string data = SDA_TEST_DATA_DIR;
  rebase_mesh_files(scene, data, data + "/import");
  EXPECT_EQ(std::get<MeshShape>(scene.objects[0].shape).file, "../corner_cube.obj");
  const Scene there = parse_scene(scene_yaml(scene), "out.yaml", data + "/import");
  EXPECT_LT((there.objects[0].pose.position - scene.objects[0].pose.position).norm(), 1e-6);
}

TEST(SceneWriter, TheEngineAndSettingsASceneWasSettledUnderAreWrittenAndReadBack) {
  Scene scene = parse(R"(name: two
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
workspace: {min: [-1, -1, -0.1], max: [1, 1, 2]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: a, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [0, 0, 0.1]}}
)");
  scene.settled_with = "simbody";
  scene.settled_settings = {{"point_contact", 1}, {"point_rest_depth_m", 3e-5}};
  const Scene again = parse(scene_yaml(scene));
  EXPECT_EQ(again.settled_with, "simbody");
  EXPECT_EQ(again.settled_settings, scene.settled_settings);
}

}  // namespace
}  // namespace sda
