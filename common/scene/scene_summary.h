// The human-readable summary `sda scene check` prints.
#pragma once

#include <ostream>

#include "common/scene/scene.h"

namespace sda {

void print_scene_summary(const Scene& scene, std::ostream& out);

}  // namespace sda
