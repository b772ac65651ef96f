// A scene as YAML in the format scene_loader.h reads (docs/scene-format.md): for scenes the
// program makes, such as generated piles. Poses keep micrometres and 1e-9 of a quaternion.
#pragma once

#include <filesystem>
#include <string>

#include "common/scene/scene.h"

namespace sda {

// The scene as a scene file. Mesh shapes keep the file and scale they were loaded from.
std::string scene_yaml(const Scene& scene);

// Each relative mesh file, named against `from_dir` (the folder of the file it was read from),
// named against `to_dir` instead: so that a scene written into another folder still finds its
// meshes. Absolute names stay as they are.
void rebase_mesh_files(Scene& scene, const std::filesystem::path& from_dir, const std::filesystem::path& to_dir);

}  // namespace sda
