// The textbook cases of docs/physics-validation.md, measured on one engine with given settings:
// where an object slides, tips, topples and lands, and how far a resting stack slips. Each
// threshold is found by bisection on the one parameter that decides it. The tests hold every
// figure to mechanics; benchmarks/contact_sweep measures them for candidate contact settings.
#pragma once

#include "common/search/engine_kind.h"
#include "worker/simulation/simulation_settings.h"

namespace sda {

// [rad] The incline from which a 0.2 × 0.2 × 0.1 m box, μ 0.6, slides more than 5 cm in 1 s.
double sliding_onset(EngineKind engine, const SimulationSettings& settings);

// [rad] The incline from which an object tips (its axis turns more than 30° within 2 s),
// friction 1.5 keeping it from sliding: a 0.1 × 0.1 × 0.3 m box standing, and a can of r 4 cm,
// L 12 cm standing on its base.
double box_tipping_angle(EngineKind engine, const SimulationSettings& settings);
double can_tipping_angle(EngineKind engine, const SimulationSettings& settings);

// The fraction of a 0.3 m box's length overhanging a board's edge at which it topples (its axis
// turns more than 10° within 2 s).
double overhang_at_toppling(EngineKind engine, const SimulationSettings& settings);

// [s] When a 0.2 m box whose base starts 0.5 m above the floor first comes within 1 mm of it,
// sampled every 2.5 ms.
double landing_time(EngineKind engine, const SimulationSettings& settings);

// [m] Three 0.3 × 0.3 × 0.2 m boxes of 2 kg stacked on a 15° incline, μ 0.6, after 2 s: how far
// each moved against the one below it, and how far the bottom one moved.
struct StackSlip {
  double middle_on_bottom = 0;
  double top_on_middle = 0;
  double bottom = 0;
};
StackSlip stack_slip_on_incline(EngineKind engine, const SimulationSettings& settings);

}  // namespace sda
