// One removal simulated and judged (paper §V), shared by `sda predict` and sdafarm.predict:
// the scene's perceived poses settled, the named object removed, its cost held to the threshold.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/scene/scene.h"
#include "common/search/job.h"

namespace sda::cli {

struct PredictionRequest {
  std::string active;                // the object to remove
  std::string cost_name;             // "": the scene's cost
  std::optional<double> threshold;   // none: the scene's
  std::string engine;                // "": the scene's own (settled_with), else simbody
  bool local = false;                // simulate only what the removal can reach
  bool record_trajectories = false;  // for --trajectory
  std::vector<std::string> set;      // --set NAME=VALUE, over the scene's settled_settings
};

struct Prediction {
  Outcome settled, out;
  CostKind cost = CostKind::weighted_swept_volume;
  double threshold = 0;
  bool accepted = false;
};

// Throws UsageError for an object the scene lacks, a cost or engine there is not, or a scene
// that does not come to rest.
Prediction predict_removal(const Scene& scene, const PredictionRequest& request);

}  // namespace sda::cli
