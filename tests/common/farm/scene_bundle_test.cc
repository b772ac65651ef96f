// Tests common/farm/scene_bundle.h: a bundle carries a scene with its meshes to another machine,
// and a hostile bundle can neither read files outside its folder nor leave files behind.
#include "common/farm/scene_bundle.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "common/scene/scene_error.h"
#include "common/scene/scene_limits.h"
#include "common/scene/scene_loader.h"
#include "common/util/text_file.h"

namespace sda {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kHeader = R"(name: bundled
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
workspace: {min: [-1, -1, -0.1], max: [1, 1, 2]}
access: {direction: [-1, 0, 0]}
objects:
)";

class SceneBundles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sda_scene_bundle_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A bundle as a stranger could send it: any text, any files, with a matching hash.
  static SceneBundle made_up(const std::string& yaml, std::vector<std::pair<std::string, std::string>> files = {}) {
    SceneBundle b;
    b.name = "scene.yaml";
    b.yaml = yaml;
    b.files = std::move(files);
    b.hash = content_hash(b);
    return b;
  }
  std::string error_of(const SceneBundle& bundle) {
    try {
      unpack_scene(bundle, dir_);
    } catch (const std::exception& e) {
      return e.what();
    }
    ADD_FAILURE() << "unpacked although it should not have";
    return "";
  }
  // What is left in the folder after an unpack.
  std::vector<std::string> left_behind() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename().string());
    return names;
  }

  fs::path dir_;
};

TEST_F(SceneBundles, AMeshSceneCrossesWithItsMeshes) {
  const SceneBundle sent =
      made_up(kHeader +
                  "  - {name: m, mesh: {file: meshes/cube.obj, scale: 0.2}, mass: 1, pose: "
                  "{xyz: [0, 0, 0.5]}}\n",
              {{"meshes/cube.obj", read_text_file(fs::path(SDA_TEST_DATA_DIR) / "unit_cube.obj")}});
  const Scene scene = unpack_scene(sent, dir_);
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_NEAR(volume(scene.objects[0].shape), 0.008, 1e-12);  // (0.2 m)³
  EXPECT_TRUE(fs::exists(dir_ / sent.hash / "meshes/cube.obj"));
}

TEST_F(SceneBundles, AMeshOutsideTheBundleIsRefusedWithoutBeingOpened) {
  // The file exists on this machine: loading it would tell the sender so (a file oracle), and
  // hand a local file of their choosing to assimp.
  const std::string absolute = (fs::path(SDA_TEST_DATA_DIR) / "unit_cube.obj").string();
  EXPECT_THAT(
      error_of(made_up(kHeader + "  - {name: m, mesh: {file: " + absolute + "}, mass: 1, pose: {xyz: [0, 0, 0.5]}}\n")),
      HasSubstr("is outside the scene's folder"));
  EXPECT_THAT(error_of(made_up(kHeader + "  - {name: m, mesh: {file: ../../../etc/hosts.obj}, mass: 1, pose: "
                                         "{xyz: [0, 0, 0.5]}}\n")),
              HasSubstr("is outside the scene's folder"));
  // The user's own scene may still name a mesh anywhere.
  EXPECT_NO_THROW(parse_scene(
      kHeader + "  - {name: m, mesh: {file: " + absolute + ", scale: 0.2}, mass: 1, pose: {xyz: [0, 0, 0.5]}}\n",
      "own.yaml", dir_));
}

TEST_F(SceneBundles, AFilePathLeavingTheFolderIsRefusedAndNothingStaysBehind) {
  EXPECT_THAT(error_of(made_up(kHeader, {{"ok.obj", "v 0 0 0\n"}, {"../escaped.obj", "v 0 0 0\n"}})),
              HasSubstr("unsafe file path '../escaped.obj'"));
  EXPECT_FALSE(fs::exists(dir_.parent_path() / "escaped.obj"));
  EXPECT_TRUE(left_behind().empty()) << left_behind().front();  // the staging folder went too
}

TEST_F(SceneBundles, BundlesPastTheirCapsAreRefusedBeforeAnythingIsWritten) {
  EXPECT_THAT(error_of(made_up(std::string(kMaxBundleYamlBytes + 1, '#'))), HasSubstr("scene file of"));
  std::vector<std::pair<std::string, std::string>> many;
  for (std::size_t i = 0; i <= kMaxBundleFiles; ++i) many.emplace_back("f" + std::to_string(i) + ".obj", "");
  EXPECT_THAT(error_of(made_up(kHeader, many)), HasSubstr("257 files, more than 256"));
  EXPECT_THAT(error_of(made_up(kHeader, {{"big.stl", std::string(kMaxMeshFileBytes + 1, '\0')}})),
              HasSubstr("'big.stl' of 67108865 bytes"));
  EXPECT_TRUE(left_behind().empty());
}

}  // namespace
}  // namespace sda
