// One removal simulated and judged (paper §V), shared by `sda predict` and sdafarm.predict:
// the scene's perceived poses settled, the named object removed, its cost held to the threshold.
// With samples, the same removal from noisy copies of that perception as well, each settled: how
// far its outcome spreads under the noise (the copies robust planning would simulate).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/scene/scene.h"
#include "common/search/job.h"
#include "common/search/sampling_settings.h"

namespace sda::cli {

struct PredictionRequest {
  std::string active;                     // the object to remove
  std::string cost_name;                  // "": the scene's cost
  std::optional<double> threshold;        // none: the scene's
  std::string engine;                     // "": the scene's own (settled_with), else simbody
  bool local = false;                     // simulate only what the removal can reach
  bool record_trajectories = false;       // for --trajectory
  std::vector<std::string> set;           // --set NAME=VALUE, over the scene's settled_settings
  SamplingSettings sampling;              // samples > 1: also from samples − 1 perturbed copies
  DropPolicy drops = DropPolicy::finite;  // as sda plan's: a fall out of the workspace is priced
};

// The removal from one noisy copy of the perception.
struct PredictionSample {
  int index = 0;  // as robust planning numbers them: 1.. (0 is the perception itself)
  Outcome out;
  int events = 0;  // passive objects it dropped, fell or tipped (common/search/events.h)
};

struct Prediction {
  Outcome settled, out;
  CostKind cost = CostKind::weighted_swept_volume;
  double threshold = 0;
  bool accepted = false;
  int events = 0;                          // of `out`
  std::vector<PredictionSample> samples;   // the noisy copies that came to rest
  std::vector<PredictionSample> left_out;  // the others, not removed from: `out` is their settling
};

// Throws UsageError for an object the scene lacks, a cost or engine there is not, or a scene
// that does not come to rest.
Prediction predict_removal(const Scene& scene, const PredictionRequest& request);

// `sda predict --json`'s document (sdafarm.predict's too): the removal judged, its events, and
// with samples each copy's outcome and the copies left out.
std::string prediction_json(const Scene& scene, const PredictionRequest& request, const Prediction& p);

}  // namespace sda::cli
