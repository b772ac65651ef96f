// The configuration a search starts from: the scene as perceived, every object at its file pose.
#pragma once

#include "common/scene/scene.h"
#include "common/search/job.h"

namespace sda {

Configuration perceived_configuration(const Scene& scene);

}  // namespace sda
