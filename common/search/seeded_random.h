// Seeded random numbers, the same on every platform, for everything in sdafarm that is random
// (pose perturbations, the test-only LCM loss).
#pragma once

#include <cstdint>
#include <string>

namespace sda {

// A random stream that is the same on every platform (splitmix64; Box–Muller for normals).
class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  double uniform();  // [0, 1)
  double normal();   // standard normal
 private:
  std::uint64_t state_;
};

// Mixes a value into a seed (for deriving one stream per sample from its inputs).
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t value);
// Mixes a text (a scene's name) into a seed.
std::uint64_t text_seed(std::uint64_t seed, const std::string& text);

}  // namespace sda
