#include "common/farm/wire.h"

#include "common/scene/scene_limits.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

namespace sda {

pose_t to_wire(const Pose& p) {
  pose_t w;
  for (int k = 0; k < 3; ++k) w.position[k] = p.position[k];
  w.orientation[0] = p.orientation.w();
  w.orientation[1] = p.orientation.x();
  w.orientation[2] = p.orientation.y();
  w.orientation[3] = p.orientation.z();
  return w;
}

std::optional<Pose> from_wire(const pose_t& w) {
  Pose p;
  p.position = {w.position[0], w.position[1], w.position[2]};
  const Eigen::Quaterniond q(w.orientation[0], w.orientation[1], w.orientation[2], w.orientation[3]);
  if (!p.position.allFinite() || !q.coeffs().allFinite() || q.norm() < 1e-9) return std::nullopt;
  // A unit quaternion is kept to the bit, so that a farm's plan is the embedded one's; only a
  // sender's drift is normalized away.
  p.orientation = std::abs(q.squaredNorm() - 1) <= 1e-12 ? q : q.normalized();
  return p;
}

configuration_t to_wire(const Configuration& c) {
  configuration_t m;
  m.num_objects = static_cast<std::int32_t>(c.objects.size());
  m.objects = c.objects;
  for (const Pose& p : c.poses) m.poses.push_back(to_wire(p));
  return m;
}

Configuration from_wire(const configuration_t& m, const char* what) {
  if (m.num_objects < 0 || m.objects.size() != static_cast<std::size_t>(m.num_objects) ||
      m.poses.size() != m.objects.size())
    throw WireError(std::string(what) + ": object and pose counts disagree");
  Configuration c;
  for (std::size_t i = 0; i < m.objects.size(); ++i) {
    if (m.objects[i] < 0 || (i > 0 && m.objects[i] <= m.objects[i - 1]))
      throw WireError(std::string(what) + ": object indices must be ascending and non-negative");
    const std::optional<Pose> p = from_wire(m.poses[i]);
    if (!p) throw WireError(std::string(what) + ": pose " + std::to_string(i) + " is not finite or not a rotation");
    c.objects.push_back(m.objects[i]);
    c.poses.push_back(*p);
  }
  return c;
}

void require_active_in(const Configuration& configuration, int active, const std::string& what) {
  if (std::find(configuration.objects.begin(), configuration.objects.end(), active) == configuration.objects.end())
    throw WireError(what + ": the active object is not in the configuration");
}

// More samples per job than this is a corrupt or hostile message, not a plan.
constexpr int kMaxSamples = 1000;
constexpr int kMaxGraspAttempts = 64;  // a worker tries SimulationSettings::max_grasp_attempts (4)

std::int64_t now_utime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

job_t to_wire(const Job& job, const WireHeader& header, const std::string& scene_hash) {
  job_t m;
  stamp(m, header);
  m.job_id = job.id;
  m.scene_hash = scene_hash;
  m.engine = std::string(to_string(job.engine));
  m.configuration = to_wire(job.configuration);
  m.active = job.active;
  m.cost = static_cast<std::int8_t>(job.cost);
  for (int i = 0; i < 6; ++i) m.weights[i] = job.weights[i];
  m.budget = std::isfinite(job.budget) ? job.budget : -1;
  m.budget_offset = job.budget_offset;
  m.live_bounds = job.live_bounds;
  m.record_trajectories = job.record_trajectories;
  m.local = job.local;
  m.priority = job.priority;
  m.samples = job.sampling.samples;
  m.position_noise = job.sampling.noise.position;
  m.rotation_noise = job.sampling.noise.rotation;
  m.sample_seed = static_cast<std::int64_t>(job.sampling.seed);
  m.statistic = job.sampling.statistic == SampleStatistic::mean ? job_t::STATISTIC_MEAN : job_t::STATISTIC_QUANTILE;
  m.quantile = job.sampling.quantile;
  m.drops = job.drops == DropPolicy::finite ? job_t::DROPS_FINITE : job_t::DROPS_INFINITE;
  m.context = to_wire(job.context);
  return m;
}

Job from_wire(const job_t& m) {
  Job job;
  job.id = m.job_id;
  job.configuration = from_wire(m.configuration, "job configuration");
  job.active = m.active;
  require_active_in(job.configuration, m.active, "job " + std::to_string(m.job_id));
  const std::optional<EngineKind> engine = parse_engine_kind(m.engine);
  if (!engine) throw WireError("job " + std::to_string(m.job_id) + ": unknown engine '" + m.engine.substr(0, 32) + "'");
  job.engine = *engine;
  if (m.cost < 0 || m.cost > job_t::COST_WEIGHTED_SWEPT_VOLUME)
    throw WireError("job " + std::to_string(m.job_id) + ": unknown cost " + std::to_string(m.cost));
  job.cost = static_cast<CostKind>(m.cost);
  for (int i = 0; i < 6; ++i) {
    if (!(m.weights[i] >= kWeightRange.min && m.weights[i] <= kWeightRange.max))
      throw WireError("job: weights must be in " + describe(kWeightRange));
    job.weights[i] = m.weights[i];
  }
  if (std::isnan(m.budget)) throw WireError("job: budget is NaN");
  job.budget = m.budget < 0 ? std::numeric_limits<double>::infinity() : m.budget;
  if (!std::isfinite(m.budget_offset)) throw WireError("job: budget_offset is not finite");
  job.budget_offset = m.budget_offset;
  job.live_bounds = m.live_bounds;
  job.record_trajectories = m.record_trajectories;
  job.local = m.local;
  job.priority = m.priority;
  const std::string which = "job " + std::to_string(m.job_id);
  if (m.samples < 0 || m.samples > kMaxSamples)
    throw WireError(which + ": samples must be in 0.." + std::to_string(kMaxSamples));
  if (!std::isfinite(m.position_noise) || m.position_noise < 0 || !std::isfinite(m.rotation_noise) ||
      m.rotation_noise < 0)
    throw WireError(which + ": pose noise must be finite and ≥ 0");
  if (m.statistic != job_t::STATISTIC_MEAN && m.statistic != job_t::STATISTIC_QUANTILE)
    throw WireError(which + ": unknown statistic " + std::to_string(m.statistic));
  if (m.statistic == job_t::STATISTIC_QUANTILE && !(m.quantile > 0 && m.quantile <= 1))
    throw WireError(which + ": quantile must be in (0, 1]");
  job.sampling.samples = std::max(1, m.samples);
  job.sampling.noise = {m.position_noise, m.rotation_noise};
  job.sampling.seed = static_cast<std::uint64_t>(m.sample_seed);
  job.sampling.statistic = m.statistic == job_t::STATISTIC_MEAN ? SampleStatistic::mean : SampleStatistic::quantile;
  job.sampling.quantile = m.quantile;
  if (m.drops != job_t::DROPS_INFINITE && m.drops != job_t::DROPS_FINITE)
    throw WireError(which + ": unknown drop policy " + std::to_string(m.drops));
  job.drops = m.drops == job_t::DROPS_FINITE ? DropPolicy::finite : DropPolicy::infinite;
  job.context = from_wire(m.context, "job context");
  for (int object : job.context.objects)
    if (std::binary_search(job.configuration.objects.begin(), job.configuration.objects.end(), object))
      throw WireError(which + ": object " + std::to_string(object) + " is in both the configuration and the context");
  return job;
}

outcome_t to_wire(const Outcome& o, const WireHeader& header, const std::string& worker_id) {
  outcome_t m;
  stamp(m, header);
  m.job_id = o.job_id;
  m.worker_id = worker_id;
  m.status = static_cast<std::int8_t>(o.status);
  m.costs.pose_shift = o.costs.pose_shift;
  m.costs.path_length = o.costs.path_length;
  m.costs.swept_volume = o.costs.swept_volume;
  m.costs.weighted_swept_volume = o.costs.weighted_swept_volume;
  m.child = to_wire(o.child);
  m.grasp = o.grasp;
  m.message = o.message;
  m.grasp_time = o.grasp_time;
  m.release_time = o.release_time;
  m.simulated_time = o.stats.simulated_time;
  m.wall_time = o.stats.wall_time;
  m.steps = o.stats.steps;
  for (const GraspAttempt& a : o.attempts) {
    m.attempt_grasps.push_back(a.grasp);
    m.attempt_statuses.push_back(static_cast<std::int8_t>(a.status));
    m.attempt_messages.push_back(a.message);
    m.attempt_wall_times.push_back(a.wall_time);
  }
  m.num_attempts = static_cast<std::int32_t>(o.attempts.size());
  for (const Drop& d : o.dropped) {
    m.dropped_objects.push_back(d.object);
    m.dropped_fall_heights.push_back(d.fall_height);
    m.dropped_costs.push_back(d.cost);
    m.dropped_left_at.push_back(to_wire(d.left_at));
  }
  m.num_dropped = static_cast<std::int32_t>(o.dropped.size());
  return m;
}

Outcome from_wire(const outcome_t& m) {
  if (m.status < outcome_t::STATUS_OK || m.status > outcome_t::STATUS_GRIPPER_BLOCKED)
    throw WireError("outcome of job " + std::to_string(m.job_id) + ": unknown status " + std::to_string(m.status));
  Outcome o;
  o.job_id = m.job_id;
  o.status = static_cast<OutcomeStatus>(m.status);
  o.costs = {m.costs.pose_shift, m.costs.path_length, m.costs.swept_volume, m.costs.weighted_swept_volume};
  for (double v : {o.costs.pose_shift, o.costs.path_length, o.costs.swept_volume, o.costs.weighted_swept_volume})
    if (std::isnan(v) || v < 0)
      throw WireError("outcome of job " + std::to_string(m.job_id) + ": a cost is NaN or negative");
  o.child = from_wire(m.child, "outcome child");
  o.grasp = m.grasp;
  o.message = m.message;
  o.grasp_time = m.grasp_time;
  o.release_time = m.release_time;
  o.stats = {m.simulated_time, m.wall_time, m.steps};
  o.worker = m.worker_id;
  if (m.num_attempts < 0 || m.num_attempts > kMaxGraspAttempts)
    throw WireError("outcome of job " + std::to_string(m.job_id) + ": " + std::to_string(m.num_attempts) +
                    " grasp attempts, more than " + std::to_string(kMaxGraspAttempts));
  for (std::int32_t i = 0; i < m.num_attempts; ++i) {
    const auto status = m.attempt_statuses[i];
    if (status < outcome_t::STATUS_OK || status > outcome_t::STATUS_GRIPPER_BLOCKED)
      throw WireError("outcome of job " + std::to_string(m.job_id) + ": grasp attempt " + std::to_string(i) +
                      " has unknown status " + std::to_string(status));
    o.attempts.push_back(
        {m.attempt_grasps[i], static_cast<OutcomeStatus>(status), m.attempt_messages[i], m.attempt_wall_times[i]});
  }
  // Which objects may have fallen is the receiver's to check against its job (every one not in
  // the child); here, only that each drop is one that a scene could have priced.
  if (m.num_dropped < 0 || m.dropped_objects.size() != static_cast<std::size_t>(m.num_dropped))
    throw WireError("outcome of job " + std::to_string(m.job_id) + ": dropped object count disagrees");
  if (m.num_dropped > 0 && o.status != OutcomeStatus::ok)
    throw WireError("outcome of job " + std::to_string(m.job_id) + ": drops on a step that is not ok");
  for (std::int32_t i = 0; i < m.num_dropped; ++i) {
    if (!(m.dropped_costs[i] >= 1 && m.dropped_costs[i] < 1e12) || !(m.dropped_fall_heights[i] >= 0) ||
        !std::isfinite(m.dropped_fall_heights[i]))
      throw WireError("outcome of job " + std::to_string(m.job_id) + ": dropped object " + std::to_string(i) +
                      " has a cost below 1 or a fall height that is negative or not finite");
    const std::optional<Pose> left_at = from_wire(m.dropped_left_at[i]);
    if (!left_at)
      throw WireError("outcome of job " + std::to_string(m.job_id) + ": where dropped object " + std::to_string(i) +
                      " left is not finite or not a rotation");
    o.dropped.push_back({m.dropped_objects[i], m.dropped_fall_heights[i], m.dropped_costs[i], *left_at});
  }
  return o;
}

scene_blob_t to_wire(const SceneBundle& b, const WireHeader& header) {
  scene_blob_t m;
  m.utime = header.utime;
  m.farm_id = header.farm_id;
  m.seq = header.seq;
  m.hash = b.hash;
  m.name = b.name;
  m.yaml = b.yaml;
  m.num_files = static_cast<std::int32_t>(b.files.size());
  for (const auto& [path, bytes] : b.files) {
    scene_file_t f;
    f.path = path;
    f.size = static_cast<std::int32_t>(bytes.size());
    f.data.assign(bytes.begin(), bytes.end());
    m.files.push_back(f);
  }
  return m;
}

SceneBundle from_wire(const scene_blob_t& m) {
  if (m.num_files < 0 || m.files.size() != static_cast<std::size_t>(m.num_files))
    throw WireError("scene blob: file count disagrees");
  SceneBundle b;
  b.hash = m.hash;
  b.name = m.name;
  b.yaml = m.yaml;
  for (const auto& f : m.files) {
    if (f.size < 0 || f.data.size() != static_cast<std::size_t>(f.size))
      throw WireError("scene blob: file size disagrees");
    b.files.emplace_back(f.path, std::string(f.data.begin(), f.data.end()));
  }
  return b;
}

}  // namespace sda
