// The MuJoCo engine (docs/simulation.md#the-two-engines): EngineSimulator runs removals over it.
#pragma once

#include <memory>

#include "worker/simulation/physics_world.h"

namespace sda {

std::unique_ptr<PhysicsEngine> mujoco_engine();

}  // namespace sda
