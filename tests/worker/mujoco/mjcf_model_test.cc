// Tests worker/mujoco/mjcf_model.h through `sda scene export --mjcf`'s document
// (worker/engines/engines.h): a file MuJoCo itself loads, with every object a free body where
// the scene puts it and its name beside it, and a non-convex mesh refused by name.
#include "worker/mujoco/mjcf_model.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/scene/scene_loader.h"
#include "worker/engines/engines.h"

namespace sda {
namespace {

TEST(MjcfModel, TheExportedSceneIsAFileMuJoCoLoadsWithEveryObjectWhereTheSceneSaysIt) {
  const Scene scene = load_scene(std::string(SDA_SOURCE_DIR) + "/scenes/examples/three_cartons.yaml");
  const std::string document = mujoco_document(scene);
  const auto file = std::filesystem::temp_directory_path() / "sdafarm-mjcf-model-test.xml";
  std::ofstream(file) << document;
  std::array<char, 1000> error{};
  mjModel* model = mj_loadXML(file.c_str(), nullptr, error.data(), static_cast<int>(error.size()));
  std::filesystem::remove(file);
  ASSERT_NE(model, nullptr) << error.data();
  // The world body and one free body per object, none for the environment (static geoms).
  EXPECT_EQ(model->nbody, 1 + static_cast<int>(scene.objects.size()));
  EXPECT_EQ(model->njnt, static_cast<int>(scene.objects.size()));
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const int body = mj_name2id(model, mjOBJ_BODY, ("object" + std::to_string(i)).c_str());
    ASSERT_GE(body, 1);
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_NEAR(model->body_pos[3 * body + axis], scene.objects[i].pose.position[axis], 1e-12);
    EXPECT_NEAR(model->body_mass[body], scene.objects[i].mass, 1e-12);
    EXPECT_NE(document.find("<!-- " + scene.objects[i].name + " -->"), std::string::npos);
  }
  mj_deleteModel(model);
}

TEST(MjcfModel, ANonConvexMeshIsRefusedByName) {
  // An L of two cubes: MuJoCo would collide it as its hull, so the document is not written.
  const Scene scene = parse_scene(R"(name: l-shape
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
workspace: {min: [-1, -1, -1], max: [1, 1, 1]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: corner_piece, mesh: {file: l_shape.obj}, mass: 1, pose: {xyz: [0, 0, 0.2]}}
)",
                                  "l.yaml", SDA_TEST_DATA_DIR);
  try {
    mujoco_document(scene);
    FAIL() << "a non-convex mesh was written";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("corner_piece"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sda
