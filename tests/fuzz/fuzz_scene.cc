// The scene loader on any bytes: a scene file (text with "objects:"), or a mesh file (PLY, STL,
// OBJ, told apart by their first bytes) that a fixed scene loads. Only SceneError may come out.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/scene/scene_error.h"
#include "common/scene/scene_loader.h"
#include "tests/fuzz/fuzz_harness.h"

namespace {

const std::string kMeshScene = R"(name: fuzz
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
workspace: {min: [-1, -1, -0.1], max: [1, 1, 2]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: m, mesh: {file: MESH, scale: 0.1}, mass: 1, pose: {xyz: [0, 0, 0.5]}}
)";

std::string mesh_name(const std::string& bytes) {
  if (bytes.rfind("ply", 0) == 0) return "m.ply";
  if (bytes.rfind("solid", 0) == 0 || bytes.size() >= 84) return "m.stl";
  return "m.obj";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sda-fuzz-scene-" + std::to_string(::getpid()));
  try {
    if (bytes.find("objects:") != std::string::npos) {
      sda::parse_scene(bytes, "fuzz.yaml", SDA_TEST_DATA_DIR);
    } else {
      std::filesystem::create_directories(dir);
      const std::string name = mesh_name(bytes);
      std::ofstream(dir / name, std::ios::binary) << bytes;
      std::string scene = kMeshScene;
      scene.replace(scene.find("MESH"), 4, name);
      sda::parse_scene(scene, "fuzz.yaml", dir);
    }
  } catch (const sda::SceneError&) {
  }
  return 0;
}
