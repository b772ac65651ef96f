// The planner's command-line flags, shared by `sda plan` and `sda-coordinator`.
#pragma once

#include <boost/program_options.hpp>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/cli/engine_flag.h"
#include "apps/cli/usage_error.h"
#include "common/scene/scene.h"
#include "coordinator/search/planner.h"

namespace sda::cli {

struct PlannerFlags {
  std::string engine;  // --engine; empty: the scene's settled_with, else simbody (engine_choice)
  std::string search = "best";
  std::string cost;
  int top_k = 2;
  double threshold = 0;
  // --drops; empty: `default_drops`, or infinite with --search paper.
  std::string drops;
  DropPolicy default_drops = DropPolicy::finite;
  double event_cost = 0;  // PlannerSettings::event_cost
  // --set NAME=VALUE: simulation settings over the scene's settled_settings (in-process only).
  std::vector<std::string> set;
  // Robust planning.
  int samples = 1;
  std::string pose_noise = "0,0";
  std::uint64_t seed = 0;
  std::string statistic = "mean";
  // Termination.
  double gap = 0;
  double resolution = 0;
  double time_limit = 0;              // [s]; 0: none
  int depth = 0;                      // lookahead depth (PlannerSettings::horizon); 0: whole orders
  std::string speculation = "bound";  // what idle simulators ask for first (PlannerSettings::speculation)
  bool predict_children = false;      // PlannerSettings::predict_children
  // A virtual farm (docs/scaling.md#the-virtual-farm): 0 runs on the real simulator threads.
  int virtual_workers = 0;
  double virtual_latency = 0.0004;  // [s] per job: the farm's measured round trip
  double virtual_job_time = 0;      // [s] > 0: every job takes this long instead of its measured time
  // --piles: plan independent piles apart. Read from here, never from a variables map, where
  // sda benchmark's --piles is a count.
  bool independent_piles = false;
};

// The virtual farm the flags ask for, on `threads` real simulator threads; nullopt without
// --virtual-workers. Throws UsageError.
std::optional<VirtualFarmSettings> virtual_farm_settings(const PlannerFlags& flags, int threads);
// Throws UsageError when the flags ask for a virtual farm: `command` does not plan on one yet.
void refuse_virtual_farm(const PlannerFlags& flags, const std::string& command);

// --samples K, --pose-noise POS,ROT and --seed S as robust planning's samples, their statistic
// the mean (sda plan, sda predict). Throws UsageError.
SamplingSettings sampling_flags(int samples, const std::string& pose_noise, std::uint64_t seed);

// `independent_piles`: offer --piles (sda benchmark has a --piles of its own).
void add_planner_flags(boost::program_options::options_description& options, PlannerFlags& flags,
                       bool independent_piles = true);

// `flags` (as a command line would hold them: {"--time-limit", "4"}) parsed as `sda plan` parses
// its planner flags, into `planner`. Throws UsageError.
boost::program_options::variables_map parse_planner_flags(const std::vector<std::string>& flags, PlannerFlags& planner);

// --engine as an engine choice, or without it the engine the scene was settled with, else
// simbody. Throws UsageError.
EngineChoice engine_choice(const PlannerFlags& flags, const Scene& scene);

// The settings the flags ask for, the scene's planner defaults filling in. Throws UsageError.
PlannerSettings planner_settings(const Scene& scene, const boost::program_options::variables_map& vm,
                                 const PlannerFlags& flags);

}  // namespace sda::cli
