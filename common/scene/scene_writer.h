// A scene as YAML in the format scene_loader.h reads (docs/scene-format.md): for scenes the
// program makes, such as generated piles. Poses keep micrometres and 1e-9 of a quaternion.
#pragma once

#include <string>

#include "common/scene/scene.h"

namespace sda {

// The scene as a scene file. Mesh shapes keep the file and scale they were loaded from.
std::string scene_yaml(const Scene& scene);

}  // namespace sda
