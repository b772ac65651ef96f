#include "worker/simulation/gripper_path.h"

#include <algorithm>

namespace sda {

double GripperPath::move_to(const Eigen::Vector3d& to, double speed, double min_time) {
  const Eigen::Vector3d from = segments_.empty() ? start_ : segments_.back().to;
  const double begin = duration();
  // s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ peaks at ds/dτ = 15/8 at τ = ½.
  const double time = std::max(1.875 * (to - from).norm() / speed, min_time);
  segments_.push_back({from, to, begin, begin + time});
  return begin + time;
}

const GripperPath::Segment* GripperPath::at(double t, double& tau) const {
  if (segments_.empty()) return nullptr;
  auto it = std::find_if(segments_.begin(), segments_.end(), [t](const Segment& s) { return t < s.end; });
  const Segment& s = it == segments_.end() ? segments_.back() : *it;
  tau = std::clamp((t - s.begin) / (s.end - s.begin), 0.0, 1.0);
  return &s;
}

std::vector<double> GripperPath::fingerprint() const {
  std::vector<double> out(start_.data(), start_.data() + 3);
  for (const auto& s : segments_) {
    out.insert(out.end(), s.to.data(), s.to.data() + 3);
    out.push_back(s.begin);
    out.push_back(s.end);
  }
  return out;
}

Eigen::Vector3d GripperPath::position(double t) const {
  double u = 0;
  const Segment* s = at(t, u);
  if (!s) return start_;
  const double shape = u * u * u * (10 - 15 * u + 6 * u * u);
  return s->from + shape * (s->to - s->from);
}

Eigen::Vector3d GripperPath::velocity(double t) const {
  double u = 0;
  const Segment* s = at(t, u);
  if (!s || t >= s->end || t < s->begin) return Eigen::Vector3d::Zero();
  const double rate = 30 * u * u * (1 - u) * (1 - u) / (s->end - s->begin);
  return rate * (s->to - s->from);
}

Eigen::Vector3d GripperPath::acceleration(double t) const {
  double u = 0;
  const Segment* s = at(t, u);
  if (!s || t >= s->end || t < s->begin) return Eigen::Vector3d::Zero();
  const double T = s->end - s->begin;
  const double rate = 60 * u * (1 - u) * (1 - 2 * u) / (T * T);
  return rate * (s->to - s->from);
}

}  // namespace sda
