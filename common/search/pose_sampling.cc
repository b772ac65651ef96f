#include "common/search/pose_sampling.h"

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace sda {

std::string_view to_string(SampleStatistic statistic) {
  return statistic == SampleStatistic::mean ? "mean" : "quantile";
}

std::uint64_t configuration_seed(std::uint64_t seed, const Configuration& configuration) {
  auto bits = [](double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  };
  std::uint64_t h = seed;
  for (std::size_t i = 0; i < configuration.objects.size(); ++i) {
    const Pose& p = configuration.poses[i];
    h = mix_seed(h, static_cast<std::uint64_t>(configuration.objects[i]));
    for (int k = 0; k < 3; ++k) h = mix_seed(h, bits(p.position[k]));
    for (double c : p.orientation.coeffs()) h = mix_seed(h, bits(c));
  }
  return h;
}

Configuration perturbed(const Configuration& configuration, const PoseNoise& noise, SeededRandom& random) {
  Configuration out = configuration;
  for (Pose& p : out.poses) {
    const Eigen::Vector3d shift(random.normal(), random.normal(), random.normal());
    Eigen::Vector3d axis(random.normal(), random.normal(), random.normal());
    const double angle = noise.rotation * random.normal();
    p.position += noise.position * shift;
    if (axis.norm() > 1e-12 && angle != 0)
      p.orientation = (Eigen::AngleAxisd(angle, axis.normalized()) * p.orientation).normalized();
  }
  return out;
}

Configuration perturbed_sample(const Configuration& configuration, int active, const SamplingSettings& sampling,
                               int i) {
  const std::uint64_t base = mix_seed(configuration_seed(sampling.seed, configuration), active);
  SeededRandom random(mix_seed(base, static_cast<std::uint64_t>(i)));
  return perturbed(configuration, sampling.noise, random);
}

PoseNoise parse_pose_noise(const std::string& text) {
  std::istringstream in(text);
  PoseNoise noise;
  double degrees = 0;
  char comma = 0;
  if (!(in >> noise.position >> comma >> degrees) || comma != ',' || !(in >> std::ws).eof())
    throw std::invalid_argument("expected POS,ROT (metres, degrees), e.g. 0.005,2; got '" + text + "'");
  if (!std::isfinite(noise.position) || !std::isfinite(degrees) || noise.position < 0 || degrees < 0)
    throw std::invalid_argument("noise must be finite and ≥ 0; got '" + text + "'");
  noise.rotation = degrees * M_PI / 180.0;
  return noise;
}

}  // namespace sda
