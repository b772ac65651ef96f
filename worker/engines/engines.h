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

// The scene, its objects where the file puts them, as the MJCF document MuJoCo simulates (for
// `sda scene export --mjcf`, to open in MuJoCo's own viewer). Throws std::invalid_argument
// naming a non-convex mesh, which MuJoCo would collide as its hull.
std::string mujoco_document(const Scene& scene);

}  // namespace sda
