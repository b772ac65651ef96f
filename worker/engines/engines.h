// A simulator for an engine named at run time (--engine), for the programs and the farm worker.
#pragma once

#include <memory>

#include "common/scene/scene.h"
#include "common/search/engine_kind.h"
#include "worker/simulation/engine_simulator.h"
#include "worker/simulation/physics_world.h"
#include "worker/simulation/simulation_settings.h"

namespace sda {

std::unique_ptr<PhysicsEngine> make_engine(EngineKind engine);
// `scene` is borrowed and must outlive the simulator.
std::unique_ptr<EngineSimulator> make_simulator(EngineKind engine, const Scene& scene,
                                                SimulationSettings settings = {});

}  // namespace sda
