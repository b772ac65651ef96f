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

// What a worker accepts: the scene file's text, each mesh (the loader's own cap), and all of it.
inline constexpr std::size_t kMaxBundleYamlBytes = 1u << 20;
inline constexpr std::size_t kMaxBundleFiles = 256;
inline constexpr std::size_t kMaxBundleBytes = 256u << 20;

// Reads the scene file and every mesh it names. `scene` is that file, already loaded.
SceneBundle bundle_scene(const std::filesystem::path& scene_file, const Scene& scene);
std::string content_hash(const SceneBundle& bundle);
// Writes the bundle under dir/<hash>/ and loads it, its meshes from that folder only. Throws
// std::runtime_error for a bundle past the caps above, whose hash does not match or whose file
// paths would leave the folder, SceneError for a bad scene. Nothing half-written stays behind.
Scene unpack_scene(const SceneBundle& bundle, const std::filesystem::path& dir);

}  // namespace sda
