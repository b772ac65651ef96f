// Tests common/scene_import/scene_import.h on SDFormat worlds and URDF files written for them
// (tests/data/import/): what maps, where it lands, and every element that cannot map, named.
#include "common/scene_import/scene_import.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "common/scene/scene_error.h"
#include "common/scene/scene_loader.h"
#include "common/scene/scene_writer.h"

namespace sda {
namespace {

using ::testing::HasSubstr;

const std::string kData = std::string(SDA_TEST_DATA_DIR) + "/import/";

ImportSettings next_to_the_data() {
  ImportSettings s;
  s.scene_dir = kData;
  return s;
}

const SceneObject& object(const Scene& scene, const std::string& name) {
  const int i = scene.object_index(name);
  EXPECT_GE(i, 0) << name;
  return scene.objects.at(static_cast<std::size_t>(std::max(i, 0)));
}

const EnvironmentPart& part(const Scene& scene, const std::string& name) {
  for (const auto& p : scene.environment)
    if (p.name == name) return p;
  ADD_FAILURE() << "no environment part " << name;
  return scene.environment.front();
}

Eigen::Quaterniond about_z(double radians) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(radians, Eigen::Vector3d::UnitZ()));
}

std::string problems_of(const std::string& file) {
  try {
    import_scene(kData + file, next_to_the_data());
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneImport, AnSdfWorldMapsStaticModelsToTheEnvironmentAndFreeModelsToObjects) {
  const ImportedScene imported = import_sdf(kData + "shelf_world.sdf", next_to_the_data());
  const Scene& scene = imported.scene;
  EXPECT_EQ(scene.name, "shelf_world");
  ASSERT_EQ(scene.objects.size(), 3u);
  ASSERT_EQ(scene.environment.size(), 2u);
  // The ground plane through the origin, facing up.
  const auto& ground = std::get<PlaneShape>(part(scene, "ground").geometry);
  EXPECT_LT((ground.normal - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_NEAR(ground.offset, 0, 1e-12);
  ASSERT_TRUE(scene.drops.floor);  // a fall off the board ends on the ground
  EXPECT_NEAR(*scene.drops.floor, 0, 1e-12);
  // The board: the static rack at x = 1 plus its nested model 0.49 up; its own μ.
  const EnvironmentPart& board = part(scene, "rack::board");
  EXPECT_LT((board.pose.position - Eigen::Vector3d(1, 0, 0.49)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(board.friction, 0.5);
  // The can: the model's pose, then the collision's 1 cm up, turned 90° about z.
  const SceneObject& can = object(scene, "can");
  EXPECT_LT((can.pose.position - Eigen::Vector3d(1, 0.2, 0.56)).norm(), 1e-12);
  EXPECT_LT(can.pose.orientation.angularDistance(about_z(M_PI / 2)), 1e-9);
  EXPECT_DOUBLE_EQ(can.mass, 0.4);
  EXPECT_DOUBLE_EQ(can.friction, 0.45);
  const auto& cylinder = std::get<CylinderShape>(can.shape);
  EXPECT_DOUBLE_EQ(cylinder.radius, 0.04);
  EXPECT_DOUBLE_EQ(cylinder.length, 0.12);
  // No <mu>: libsdformat's default of 1 is not the file's word; the scene's default, noted.
  EXPECT_DOUBLE_EQ(object(scene, "carton").friction, kDefaultFriction);
  EXPECT_THAT(imported.notes, ::testing::Contains(HasSubstr("3 collision(s) give no friction coefficient: 0.6 used")));
  // The product's mesh by relative URI; its centroid 0.075 m from the file's corner origin.
  const SceneObject& product = object(scene, "product");
  EXPECT_LT((product.pose.position - Eigen::Vector3d(0.9, -0.425, 0.575)).norm(), 1e-6);
  EXPECT_EQ(std::get<MeshShape>(product.shape).file, "meshes/corner_cube.obj");
  // The workspace holds every object and box, 0.1 m wider.
  EXPECT_NEAR(scene.workspace.max.z(), 0.7 + 0.1, 1e-6);  // the carton's top
}

TEST(SceneImport, AnImportedSceneWrittenOutReadsBackAsAScene) {
  const ImportedScene imported = import_sdf(kData + "shelf_world.sdf", next_to_the_data());
  const Scene again = parse_scene(scene_yaml(imported.scene), "again.yaml", kData);
  ASSERT_EQ(again.objects.size(), imported.scene.objects.size());
  for (std::size_t i = 0; i < again.objects.size(); ++i)
    EXPECT_LT((again.objects[i].pose.position - imported.scene.objects[i].pose.position).norm(), 1e-6)
        << again.objects[i].name;
}

TEST(SceneImport, EveryElementAnSdfWorldCannotMapIsNamedWithItsLine) {
  const std::string what = problems_of("unmappable.sdf");
  EXPECT_THAT(what, HasSubstr("unmappable.sdf:6: /sdf/world[@name=\"unmappable\"]/gravity: gravity 0 0 -1.62"));
  EXPECT_THAT(what, HasSubstr("model[@name=\"ball\"]/link[@name=\"body\"]/collision[@name=\"c\"]: an object's sphere"));
  EXPECT_THAT(what, HasSubstr("model[@name=\"arm\"]: has 2 links: an object is one rigid body"));
  EXPECT_THAT(what, HasSubstr("mesh URI 'model://coke_can/meshes/coke_can.dae' is not a file path"));
  EXPECT_THAT(what, HasSubstr("mesh scale 1 2 1 is not uniform"));
  EXPECT_THAT(what, HasSubstr("model[@name=\"massless\"]/link[@name=\"body\"]: gives no inertial mass"));
  EXPECT_THAT(what, ::testing::Not(HasSubstr("has 0 collisions")));  // a refused mesh is named once
}

TEST(SceneImport, AUrdfMapsFixedLinksToTheEnvironmentAndFloatingOnesToObjects) {
  const ImportedScene imported = import_urdf(kData + "container.urdf", next_to_the_data());
  const Scene& scene = imported.scene;
  EXPECT_EQ(scene.name, "container");
  ASSERT_EQ(scene.objects.size(), 3u);
  ASSERT_EQ(scene.environment.size(), 2u);
  EXPECT_LT((part(scene, "floor").pose.position - Eigen::Vector3d(0.5, 0, -0.05)).norm(), 1e-12);
  // Fixed to the floor link, itself 0.1 m along x: 0.1 + 1.1 along x and 0.5 m up.
  EXPECT_LT((part(scene, "back_wall").pose.position - Eigen::Vector3d(1.2, 0, 0.5)).norm(), 1e-12);
  const SceneObject& a = object(scene, "carton_a");
  EXPECT_LT((a.pose.position - Eigen::Vector3d(0.9, -0.2, 0.15)).norm(), 1e-12);
  EXPECT_LT(a.pose.orientation.angularDistance(about_z(0.5)), 1e-9);
  EXPECT_DOUBLE_EQ(a.mass, 4);
  // The mesh named relative to the URDF; the 0.1 m cube's centroid 5 cm from its corner.
  EXPECT_LT((object(scene, "block").pose.position - Eigen::Vector3d(0.35, 0.05, 0.05)).norm(), 1e-6);
}

TEST(SceneImport, EveryElementAUrdfCannotMapIsNamedByItsPath) {
  const std::string what = problems_of("arm.urdf");
  EXPECT_THAT(what, HasSubstr("/robot/joint[@name='shoulder_pan']: is a revolute joint"));
  EXPECT_THAT(what, HasSubstr("/robot/link[@name='tool']/collision[1]: mesh "
                              "'package://arm_description/meshes/tool.stl' is not a file path"));
  EXPECT_THAT(what, HasSubstr("has no free model or link"));
}

TEST(SceneImport, FilesThatAreNotWorldsAreRefusedByName) {
  EXPECT_THAT(problems_of("nope.urdf"), HasSubstr("nope.urdf: cannot be read"));
  EXPECT_THAT(problems_of("meshes/corner_cube.obj"), HasSubstr("is neither .sdf, .world nor .urdf"));
  const std::string broken = testing::TempDir() + "broken.urdf";
  std::ofstream(broken) << "<robot name='x'><link name='a'></robot>";
  try {
    import_urdf(broken, {});
    ADD_FAILURE() << "a broken URDF imported";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("broken.urdf"));
  }
  const std::string bad_sdf = testing::TempDir() + "broken.sdf";
  std::ofstream(bad_sdf) << "<sdf version='1.8'><world name='w'><model name='m'></world></sdf>";
  EXPECT_THROW(import_sdf(bad_sdf, {}), SceneError);
}

}  // namespace
}  // namespace sda
