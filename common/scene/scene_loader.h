// Reads a scene file (YAML; the format is in README.md, "Scene files") and validates all of it.
#pragma once

#include <filesystem>
#include <string>

#include "common/scene/scene.h"

namespace sda {

// Where a scene's mesh files may be. A user's own scene may name any file; a scene that came
// over the network (a farm's bundle) only files inside its own folder.
enum class MeshFiles { anywhere, inside_base_dir };

// Throws SceneError listing every problem (file:line: key: message); nothing is half-loaded.
Scene load_scene(const std::filesystem::path& file, MeshFiles meshes = MeshFiles::anywhere);
// The same from text: `source` names it in messages, mesh files resolve against `base_dir`.
Scene parse_scene(const std::string& yaml_text, const std::string& source, const std::filesystem::path& base_dir,
                  MeshFiles meshes = MeshFiles::anywhere);

}  // namespace sda
