// Robust planning against perception noise: a node's cost as a statistic over simulations of
// perturbed copies of its configuration. Every random number comes from a seed and the content
// of what is perturbed, so a sample is the same in any thread, process or order of work.
#pragma once

#include <cstdint>
#include <string>

#include "common/search/job.h"
#include "common/search/sampling_settings.h"
#include "common/search/seeded_random.h"

namespace sda {

// A seed that depends on the configuration's objects and the exact bits of its poses.
std::uint64_t configuration_seed(std::uint64_t seed, const Configuration& configuration);

// Every pose moved by N(0, σ) per axis and turned by N(0, σ_rot) about a uniformly random axis.
Configuration perturbed(const Configuration& configuration, const PoseNoise& noise, SeededRandom& random);

// Sample i ≥ 1 of a removal of object `active` from `configuration` under robust planning,
// before it is settled: what SamplingSimulator simulates and `sda predict --samples` shows.
Configuration perturbed_sample(const Configuration& configuration, int active, const SamplingSettings& sampling, int i);

// "0.005,2" → {0.005 m, 2°}; throws std::invalid_argument naming the problem.
PoseNoise parse_pose_noise(const std::string& text);

}  // namespace sda
