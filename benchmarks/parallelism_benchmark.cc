// Search parallelism: does the planner keep N workers busy? Records the outcomes of a real
// plan (Simbody with locality, 2 threads, --gap/--time-limit of the recording; every removal
// simulated to its end, and answered under its job's budget), then replays the plan for each N
// on a virtual farm of N workers (common/search/virtual_farm_dispatcher.h) where every job takes
// --delay virtual seconds: answered by its recorded outcome under the job's budget, or, for a
// removal the recording lacks, by the synthetic simulator's (a pure function of the job, no
// physics; named in the output). Every N sees the same answers, so the plan must be the same.
// --save-recording FILE keeps a recording, --load-recording FILE replays one without
// simulating. --unrecorded simulate answers what the recording lacks by simulating it (and
// recording it) instead, so that speculation follows physics, never a made-up subtree;
// --virtual-workers 64,256 replays those farm sizes only. Efficiency = busy lane time / (N · virtual time); "useful"
// counts only the simulations the search used, not speculation it never needed. The limit is max(W / N, D) job times, W
// the simulations one worker's search uses and D the removals of a sequence (a child is its parent's outcome).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/costs/cost_kind.h"
#include "common/farm/wire.h"
#include "common/scene/scene_loader.h"
#include "common/search/engine_kind.h"
#include "common/search/perceived_configuration.h"
#include "common/search/thread_pool_dispatcher.h"
#include "common/search/virtual_farm_dispatcher.h"
#include "coordinator/search/planner.h"
#include "worker/engines/engines.h"
#include "worker/simulation/local_simulator.h"
#include "worker/synthetic/synthetic_simulator.h"

namespace {

using Clock = std::chrono::steady_clock;

// Every removal's complete outcome (simulated without a budget), by its exact configuration
// and active object.
using Recording = std::map<std::vector<double>, sda::Outcome>;

// What a simulation of `job` under its budget proves, from the complete outcome: a monotone
// cost that ends above the budget passed it on the way, so the job would have stopped
// (exceeds_budget, with the complete cost as its bound). Both the recording search and every
// replay see this same answer, so a speculative job asked under a looser budget than the one
// a single worker's search would have used is still answered by the physics, not made up.
sda::Outcome under_budget(sda::Outcome complete, const sda::Job& job) {
  if (complete.status != sda::OutcomeStatus::exceeds_budget && sda::is_monotone_cost(job.cost) &&
      complete.dropped.empty() && complete.costs.value(job.cost) > job.budget)
    complete.status = sda::OutcomeStatus::exceeds_budget;
  complete.job_id = job.id;
  return complete;
}

// A removal: the configuration to the bit and the object.
std::vector<double> key_of(const sda::Configuration& c, int active) {
  std::vector<double> key{static_cast<double>(active)};
  sda::append_exact(key, c);
  return key;
}

// `job` simulated to its end, with no budget, recorded in `recorded` (under `mutex`), and
// answered under the job's budget.
sda::Outcome simulate_and_record(const sda::Simulator& inner, const sda::Job& job, Recording& recorded,
                                 std::mutex& mutex) {
  sda::Job complete = job;
  complete.budget = std::numeric_limits<double>::infinity();
  complete.live_budget = nullptr;
  sda::Outcome out = inner.simulate(complete);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    recorded[key_of(job.configuration, job.active)] = out;
  }
  return under_budget(std::move(out), job);
}

// Simulates every job to its end, records it, and answers under the job's budget.
class RecordingSimulator final : public sda::Simulator {
 public:
  RecordingSimulator(const sda::Simulator& inner, Recording& recorded) : inner_(inner), recorded_(recorded) {}
  sda::Outcome simulate(const sda::Job& job) const override {
    return simulate_and_record(inner_, job, recorded_, mutex_);
  }
  sda::Outcome settle(const sda::Configuration& c) const override { return inner_.settle(c); }

 private:
  const sda::Simulator& inner_;
  Recording& recorded_;
  mutable std::mutex mutex_;
};

// Answers a job by its recorded outcome under the job's budget. A removal the recording lacks
// (speculation ahead of what one worker's search asked) is simulated and recorded when `fill`
// is given, so that every answer is physics; else made up by the synthetic simulator.
class ReplaySimulator final : public sda::Simulator {
 public:
  ReplaySimulator(Recording& recorded, const sda::Simulator* fill)
      : recorded_(recorded), fill_(fill), synthetic_(1, 0.1, 0) {}
  sda::Outcome simulate(const sda::Job& job) const override {
    const std::vector<double> key = key_of(job.configuration, job.active);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      const auto recorded = recorded_.find(key);
      if (recorded != recorded_.end()) return under_budget(recorded->second, job);
    }
    ++unrecorded_jobs_;
    return fill_ ? simulate_and_record(*fill_, job, recorded_, mutex_) : synthetic_.simulate(job);
  }
  sda::Outcome settle(const sda::Configuration& c) const override { return synthetic_.settle(c); }
  std::int64_t unrecorded_jobs() const { return unrecorded_jobs_; }

 private:
  Recording& recorded_;
  const sda::Simulator* fill_;
  sda::SyntheticSimulator synthetic_;
  mutable std::mutex mutex_;
  mutable std::atomic<std::int64_t> unrecorded_jobs_{0};
};

// The recording's entry that holds the root configuration (no removal has active −2).
const std::vector<double> kRootKey{-2};

// A recording on disk, so that one recording serves many replays: per removal, its key's
// doubles, its outcome as an LCM outcome_t and its child's poses as doubles, each
// length-prefixed.
void write_bytes(std::ofstream& out, const std::vector<std::uint8_t>& bytes) {
  const auto size = static_cast<std::uint64_t>(bytes.size());
  out.write(reinterpret_cast<const char*>(&size), sizeof size);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(size));
}

std::vector<std::uint8_t> read_bytes(std::ifstream& in) {
  std::uint64_t size = 0;
  if (!in.read(reinterpret_cast<char*>(&size), sizeof size)) return {};
  if (size > (1u << 30)) throw std::runtime_error("recording: a record of more than 1 GiB");
  std::vector<std::uint8_t> bytes(size);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
    throw std::runtime_error("recording: truncated");
  return bytes;
}

std::vector<std::uint8_t> bytes_of(const std::vector<double>& values) {
  const auto* data = reinterpret_cast<const std::uint8_t*>(values.data());
  return {data, data + values.size() * sizeof(double)};
}

std::vector<double> doubles_of(const std::vector<std::uint8_t>& bytes, const std::string& file) {
  if (bytes.size() % sizeof(double) != 0) throw std::runtime_error(file + ": not a recording");
  std::vector<double> values(bytes.size() / sizeof(double));
  std::copy(bytes.begin(), bytes.end(), reinterpret_cast<std::uint8_t*>(values.data()));
  return values;
}

// The child's poses to the bit, beside outcome_t: the wire keeps a unit quaternion as it is but
// normalizes one off by more than 1e-12, and a child changed in its last bits would match no
// recorded removal.
std::vector<double> exact_poses(const sda::Configuration& c) {
  std::vector<double> v;
  for (const sda::Pose& p : c.poses) {
    v.insert(v.end(), p.position.data(), p.position.data() + 3);
    v.insert(v.end(), p.orientation.coeffs().data(), p.orientation.coeffs().data() + 4);
  }
  return v;
}

void restore_poses(sda::Configuration& c, const std::vector<double>& v, const std::string& file) {
  if (v.size() != 7 * c.poses.size()) throw std::runtime_error(file + ": poses and objects disagree");
  for (std::size_t i = 0; i < c.poses.size(); ++i) {
    c.poses[i].position = Eigen::Vector3d(v[7 * i], v[7 * i + 1], v[7 * i + 2]);
    c.poses[i].orientation.coeffs() = Eigen::Vector4d(v[7 * i + 3], v[7 * i + 4], v[7 * i + 5], v[7 * i + 6]);
  }
}

void save(const Recording& recording, const std::string& file) {
  std::ofstream out(file, std::ios::binary);
  const sda::WireHeader header;
  for (const auto& [key, outcome] : recording) {
    write_bytes(out, bytes_of(key));
    write_bytes(out, sda::encode(sda::to_wire(outcome, header, "recording")));
    write_bytes(out, bytes_of(exact_poses(outcome.child)));
  }
  if (!out) throw std::runtime_error("could not write " + file);
}

Recording load(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("could not read " + file);
  Recording recording;
  for (;;) {
    const std::vector<std::uint8_t> key_bytes = read_bytes(in);
    if (key_bytes.empty()) break;
    const std::vector<std::uint8_t> outcome_bytes = read_bytes(in), pose_bytes = read_bytes(in);
    sda::Outcome outcome;
    try {
      outcome = sda::from_wire(sda::decode<sda::outcome_t>(outcome_bytes.data(), outcome_bytes.size(), "outcome"));
    } catch (const sda::WireError& e) {  // outcomes are stored as outcome_t: its fields may have changed since
      throw std::runtime_error(file + ": " + e.what() + " (recorded with other wire types? record it again)");
    }
    restore_poses(outcome.child, doubles_of(pose_bytes, file), file);
    recording[doubles_of(key_bytes, file)] = std::move(outcome);
  }
  return recording;
}

// "1,8,64": the farm sizes to replay, smallest first.
std::vector<int> parse_counts(const std::string& list) {
  std::vector<int> counts;
  std::size_t at = 0;
  while (at <= list.size()) {
    const std::size_t comma = std::min(list.find(',', at), list.size());
    const int n = std::stoi(list.substr(at, comma - at));
    if (n < 1 || n > 1 << 20) throw std::invalid_argument("--virtual-workers: " + list + ": each count from 1 to 2^20");
    counts.push_back(n);
    at = comma + 1;
  }
  std::sort(counts.begin(), counts.end());  // one worker first: the limits need its W
  return counts;
}

std::string order_of(const sda::Scene& scene, const sda::Plan& plan) {
  if (plan.ranked.empty()) return "(none)";
  std::string s;
  for (int i : plan.ranked[0].order) s += (s.empty() ? "" : " ") + scene.objects[i].name;
  return s;
}

}  // namespace

static int run(int argc, char** argv) {
  std::string scene_file = "scenes/benchmark/block12.yaml";
  double record_gap = 0.01, record_time = 300, replay_gap = 0, delay = 0.02, replay_time = 600;
  std::string speculation = "bound";  // the planner's default
  std::string save_file, load_file, engine_name = "simbody";
  sda::DropPolicy drops = sda::DropPolicy::finite;  // sda plan's default
  std::vector<int> counts = {1, 2, 8, 64, 256, 1024};
  bool simulate_unrecorded = false;
  bool predict_children = false;  // the planner's default
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--scene")
      scene_file = value;
    else if (flag == "--record-gap")
      record_gap = std::stod(value);
    else if (flag == "--record-time")
      record_time = std::stod(value);
    else if (flag == "--gap")
      replay_gap = std::stod(value);
    else if (flag == "--time-limit")
      replay_time = std::stod(value);
    else if (flag == "--delay")
      delay = std::stod(value);
    else if (flag == "--save-recording")
      save_file = value;
    else if (flag == "--load-recording")
      load_file = value;
    else if (flag == "--engine" && (value == "simbody" || value == "mujoco"))
      engine_name = value;
    else if (flag == "--drops" && (value == "finite" || value == "infinite"))
      drops = value == "finite" ? sda::DropPolicy::finite : sda::DropPolicy::infinite;
    else if (flag == "--unrecorded" && (value == "synthetic" || value == "simulate"))
      simulate_unrecorded = value == "simulate";
    else if (flag == "--virtual-workers")
      counts = parse_counts(value);
    else if (flag == "--speculation" && (value == "bound" || value == "visit"))
      speculation = value;
    else if (flag == "--predict-children" && (value == "on" || value == "off"))
      predict_children = value == "on";
    else {
      std::fprintf(stderr, "parallelism_benchmark: unknown flag or value: %s %s\n", flag.c_str(), value.c_str());
      return 2;
    }
  }
  const sda::Scene scene = sda::load_scene(scene_file);
  const sda::EngineKind engine = engine_name == "mujoco" ? sda::EngineKind::mujoco : sda::EngineKind::simbody;
  const std::unique_ptr<sda::EngineSimulator> physics = sda::make_simulator(engine, scene);
  const sda::LocalSimulator local(scene, *physics, physics->settings());
  sda::Configuration root = physics->settle(sda::perceived_configuration(scene)).child;

  Recording recorded;
  if (!load_file.empty()) {
    recorded = load(load_file);
    // The recording's own root: a settle in another process need not agree to the bit.
    if (const auto it = recorded.find(kRootKey); it != recorded.end()) root = it->second.child;
    std::printf("loaded %zu removals of %s from %s\n", recorded.size(), scene.name.c_str(), load_file.c_str());
  } else {
    const RecordingSimulator recording(local, recorded);
    sda::PlannerSettings settings;
    settings.gap = record_gap;
    settings.drops = drops;
    settings.engine = engine;
    settings.time_limit = record_time;
    settings.predict_children = predict_children;
    sda::ThreadPoolDispatcher dispatcher(recording, 2);
    sda::Planner planner(scene, dispatcher, settings);
    const auto start = Clock::now();
    const sda::Plan plan = planner.plan(root);
    std::printf("recorded %zu removals of %s in %.0f s (%s, --local, 2 threads, gap %g, %s)\n", recorded.size(),
                scene.name.c_str(), std::chrono::duration<double>(Clock::now() - start).count(), engine_name.c_str(),
                record_gap, std::string(sda::to_string(plan.status)).c_str());
    sda::Outcome settled;
    settled.child = root;
    recorded[kRootKey] = settled;
    if (!save_file.empty()) save(recorded, save_file);
  }
  std::printf(
      "replay on a virtual farm: %.0f ms per job, gap %g, time limit %g virtual s, speculation by %s%s, unrecorded "
      "removals %s\n",
      delay * 1000, replay_gap, replay_time, speculation.c_str(), predict_children ? " with predicted children" : "",
      simulate_unrecorded ? "simulated (and recorded)" : "made up by the synthetic simulator");
  std::printf("%6s %10s %9s %7s %10s %9s %9s %11s %8s %9s %8s %10s  %s\n", "N", "virtual s", "job times", "first",
              "jobs run", simulate_unrecorded ? "simulated" : "synthetic", "used", "efficiency", "useful", "limit",
              "ratio", "best", "best order");
  // The limit needs W, the simulations one worker's search uses: a replay on one worker comes
  // first, printed only when asked for.
  const bool one_asked = std::find(counts.begin(), counts.end(), 1) != counts.end();
  if (!one_asked) counts.insert(counts.begin(), 1);
  std::int64_t one_worker_used = 0;
  for (int n : counts) {
    const ReplaySimulator replay(recorded, simulate_unrecorded ? &local : nullptr);
    sda::VirtualFarmDispatcher farm(replay, {n, 2, 0, delay});
    sda::PlannerSettings settings;
    settings.gap = replay_gap;
    settings.drops = drops;
    settings.engine = engine;
    settings.time_limit = replay_time;
    settings.clock = [&farm] { return farm.now(); };
    settings.speculation = speculation == "bound" ? sda::SpeculationOrder::bound : sda::SpeculationOrder::visit;
    settings.predict_children = predict_children;
    sda::Planner planner(scene, farm, settings);
    const sda::Plan plan = planner.plan(root);
    const double wall = farm.now();
    const auto jobs = plan.statistics.simulations_run;
    const auto used = jobs - plan.statistics.simulations_unnecessary;
    if (n == 1) one_worker_used = used;
    if (n == 1 && !one_asked) continue;
    const auto busy = [&](std::int64_t count) { return static_cast<double>(count) * delay / (n * wall); };
    // A proof of W simulations on N workers takes at least max(W / N, D) job times.
    const double depth = static_cast<double>(root.objects.size()) - 1;
    const double limit = std::max(static_cast<double>(one_worker_used) / n, depth);
    std::printf("%6d %10.2f %9.1f %7.1f %10lld %9lld %9lld %11.3f %8.3f %9.1f %8.2f %10.4f  %s\n", n, wall,
                wall / delay, plan.time_to_first_sequence / delay, static_cast<long long>(jobs),
                static_cast<long long>(replay.unrecorded_jobs()), static_cast<long long>(used), busy(jobs), busy(used),
                limit, wall / delay / limit, plan.ranked.empty() ? 0.0 : plan.ranked[0].cost,
                order_of(scene, plan).c_str());
    std::fflush(stdout);
  }
  if (simulate_unrecorded && !save_file.empty()) save(recorded, save_file);  // with what the replays simulated
  return 0;
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // a bad flag or file: one line, not an abort
    std::fprintf(stderr, "parallelism_benchmark: %s\n", e.what());
    return 2;
  }
}
