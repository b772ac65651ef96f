// A scene with every file it refers to, addressed by the hash of its content: what a worker on
// another machine needs to load the coordinator's scene, sent once per worker.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "common/scene/scene.h"

namespace sda {

struct SceneBundle {
  std::string name;                                        // the scene file's name
  std::string yaml;                                        // its text
  std::vector<std::pair<std::string, std::string>> files;  // mesh path as written in the scene, bytes
  std::string hash;                                        // FNV-1a 64 over all of the above, hex
};

// Reads the scene file and every mesh it names. `scene` is that file, already loaded.
SceneBundle bundle_scene(const std::filesystem::path& scene_file, const Scene& scene);
std::string content_hash(const SceneBundle& bundle);
// Writes the bundle under dir/<hash>/ and loads it. Throws std::runtime_error for a bundle whose
// hash does not match or whose file paths would leave that folder, SceneError for a bad scene.
Scene unpack_scene(const SceneBundle& bundle, const std::filesystem::path& dir);

}  // namespace sda
