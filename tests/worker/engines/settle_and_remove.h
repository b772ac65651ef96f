// For tests of one removal on a real engine: a scene from the source tree or from text, settled,
// then one object removed from where it settled.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "common/scene/scene_loader.h"
#include "common/search/perceived_configuration.h"
#include "worker/engines/engines.h"

namespace sda {

inline Scene scene_file(const std::string& relative) {
  return load_scene(std::string(SDA_SOURCE_DIR) + "/" + relative);
}
inline Scene scene_text(const std::string& yaml) { return parse_scene(yaml, "inline.yaml", SDA_TEST_DATA_DIR); }

struct Removed {
  Configuration settled;  // where the objects came to rest before the removal
  Outcome outcome;
};

inline Removed settle_and_remove(const Scene& scene, const std::string& name, const SimulationSettings& settings = {},
                                 bool trajectories = false, EngineKind engine = EngineKind::simbody,
                                 DropPolicy drops = DropPolicy::infinite) {
  const auto simulator = make_simulator(engine, scene, settings);
  const Outcome settled = simulator->settle(perceived_configuration(scene));
  EXPECT_EQ(settled.status, OutcomeStatus::ok) << settled.message;
  Job job;
  job.configuration = settled.child;
  job.active = scene.object_index(name);
  job.engine = engine;
  job.record_trajectories = trajectories;
  job.drops = drops;
  return {settled.child, simulator->simulate(job)};
}

// Test names end in the engine's name: Removal.StackSettlesWhereItStands/mujoco.
inline std::string engine_name(const testing::TestParamInfo<EngineKind>& info) {
  return std::string(to_string(info.param));
}

}  // namespace sda
