// Reads a scene file (YAML; the format is in README.md, "Scene files") and validates all of it.
#pragma once

#include <filesystem>
#include <string>

#include "common/scene/scene.h"

namespace sda {

// Throws SceneError listing every problem (file:line: key: message); nothing is half-loaded.
Scene load_scene(const std::filesystem::path& file);
// The same from text: `source` names it in messages, mesh files resolve against `base_dir`.
Scene parse_scene(const std::string& yaml_text, const std::string& source, const std::filesystem::path& base_dir);

}  // namespace sda
