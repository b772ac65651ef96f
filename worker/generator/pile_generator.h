// Generated piles (sda scene generate): objects of realistic sizes dropped one at a time at
// random poses into a container or onto the boards of a shelf, each drop settled in the
// simulator, so that the pile is as messy as real ones: tipped, leaning, stacked. The same
// request gives the same scene, to the bit.
#pragma once

#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "common/scene/scene.h"
#include "common/search/engine_kind.h"
#include "worker/generator/products.h"
#include "worker/simulation/simulation_settings.h"

namespace sda {

enum class PileKind { container, shelf };

std::string_view to_string(PileKind kind);

struct PileRequest {
  PileKind kind = PileKind::container;
  int objects = 8;           // 1..40
  std::vector<Product> mix;  // each object's kind is drawn uniformly from it; empty: the kind's own
  std::uint64_t seed = 0;
  EngineKind engine = EngineKind::mujoco;  // the simulator that settles every drop
  // Its settings (Simbody's point contact, say); each drop loosens only its settling limits.
  SimulationSettings settings;
};

// How messy a pile came out.
struct PileShape {
  int leaning = 0;  // objects turned more than 10° from resting on a face (a can's side counts as a face)
  int tipped = 0;   // objects whose own z axis (a product's height) is more than 30° off the vertical
  int stacked = 0;  // objects whose lowest point is more than 1 cm above the floor or board under them
  int redrawn = 0;  // drops redrawn because the object left the workspace or did not come to rest
};

struct GeneratedPile {
  Scene scene;
  PileShape shape;
};

// The empty container or shelf of the kind: environment, workspace, access, gripper, planner.
Scene pile_template(PileKind kind);

// Throws std::invalid_argument for a bad request and std::runtime_error when no resting pile was
// found within the redraw cap. `placed` (may be empty) hears each object as it comes to rest.
GeneratedPile generate_pile(const PileRequest& request, const std::function<void(int placed)>& placed = {});

PileShape pile_shape(const Scene& scene, PileKind kind);

}  // namespace sda
