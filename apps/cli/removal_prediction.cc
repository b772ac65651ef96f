#include "apps/cli/removal_prediction.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "apps/cli/engine_flag.h"
#include "apps/cli/plan_run.h"
#include "apps/cli/usage_error.h"
#include "common/search/events.h"
#include "common/search/pose_sampling.h"
#include "coordinator/report/report_json.h"
#include "worker/engines/simulator_stack.h"

namespace sda::cli {

Prediction predict_removal(const Scene& scene, const PredictionRequest& request) {
  const int index = scene.object_index(request.active);
  if (index < 0) throw UsageError("the scene has no object '" + request.active + "'");
  Prediction p;
  p.cost = scene.planner.cost;
  if (!request.cost_name.empty()) {
    const auto parsed = parse_cost_kind(request.cost_name);
    if (!parsed) throw UsageError("--cost: unknown cost '" + request.cost_name + "'");
    p.cost = *parsed;
  }
  p.threshold = request.threshold.value_or(scene.planner.threshold);
  const EngineKind engine = engine_from_flag(engine_or_scenes(request.engine, scene.settled_with));
  say_the_scenes_engine(request.engine, scene);
  const SimulatorStack simulator(scene, engine_choice_of(engine), 0, simulation_settings(scene, request.set));
  p.settled = settle_perceived(simulator, scene, to_string(engine));
  Job job;
  job.configuration = p.settled.child;
  job.active = index;
  job.cost = p.cost;
  job.weights = scene.planner.weights;
  job.record_trajectories = request.record_trajectories;
  job.engine = engine;
  job.local = request.local;
  job.drops = request.drops;
  p.out = simulator.simulate(job);
  p.accepted = p.out.status == OutcomeStatus::ok && p.out.cost(p.cost) <= p.threshold;
  p.events = count_events(job.configuration, p.out);
  job.record_trajectories = false;
  for (int i = 1; i < request.sampling.samples; ++i) {
    const Outcome settled = simulator.settle(perturbed_sample(p.settled.child, index, request.sampling, i));
    if (settled.status != OutcomeStatus::ok) {  // a perception that cannot be: robust planning leaves it out
      p.left_out.push_back({i, settled, 0});
      continue;
    }
    job.configuration = settled.child;
    PredictionSample sample{i, simulator.simulate(job), 0};
    sample.events = count_events(job.configuration, sample.out);
    p.samples.push_back(std::move(sample));
  }
  return p;
}

std::string prediction_json(const Scene& scene, const PredictionRequest& request, const Prediction& p) {
  using json = nlohmann::ordered_json;
  json doc = judged_removal_json(
      {scene.name, request.active, p.out, p.cost, p.threshold, p.accepted, p.settled.stats.wall_time});
  doc["events"] = p.events;
  doc["drops"] = std::string(to_string(request.drops));
  doc["dropped"] = dropped_json(scene, p.out);
  if (request.sampling.samples > 1) {
    json samples = json::array(), left_out = json::array();
    for (const PredictionSample& s : p.samples) {
      const double value = s.out.cost(p.cost);
      samples.push_back({{"index", s.index},
                         {"status", to_string(s.out.status)},
                         {"value", std::isfinite(value) ? json(value) : json(nullptr)},
                         {"events", s.events},
                         {"grasp", s.out.grasp},
                         {"message", s.out.message}});
    }
    for (const PredictionSample& s : p.left_out)
      left_out.push_back({{"index", s.index}, {"status", to_string(s.out.status)}, {"message", s.out.message}});
    doc["samples"] = samples;
    doc["left_out"] = left_out;
  }
  return doc.dump(1);
}

}  // namespace sda::cli
