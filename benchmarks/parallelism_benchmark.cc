// Search parallelism: does the planner keep N workers busy? Records the outcomes of a real
// plan (Simbody with locality, 2 threads, --gap/--time-limit of the recording), then replays the
// plan for each N on a virtual farm of N workers (common/search/virtual_farm_dispatcher.h) where
// every job takes --delay virtual seconds: answered by its recorded outcome, or, for a job the
// recording lacks, by the synthetic simulator's (a pure function of the job, no physics; named
// in the output). Every N sees the same answers, so the plan must be the same. Efficiency = busy
// lane time / (N · virtual time); "useful" counts only the simulations the search used, not
// speculation it never needed. The limit is max(W / N, D) job times, W the simulations one
// worker's search uses and D the removals of a sequence (a child is its parent's outcome).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/scene/scene_loader.h"
#include "common/search/perceived_configuration.h"
#include "common/search/thread_pool_dispatcher.h"
#include "common/search/virtual_farm_dispatcher.h"
#include "coordinator/search/planner.h"
#include "worker/simbody/simbody_simulator.h"
#include "worker/simulation/local_simulator.h"
#include "worker/synthetic/synthetic_simulator.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Recorded {
  double budget;  // the job's
  sda::Outcome outcome;
};
// Every outcome of each removal, with the budget it ran under.
using Recording = std::map<std::vector<double>, std::vector<Recorded>>;

// What a simulation of `job` may return, from the recording: a complete outcome is valid for any
// budget; a budget-stopped one for a budget no larger than the one it was stopped by.
const sda::Outcome* answer(const Recording& recording, const sda::Job& job, const std::vector<double>& key) {
  const auto hit = recording.find(key);
  if (hit == recording.end()) return nullptr;
  const sda::Outcome* stopped = nullptr;
  for (const auto& r : hit->second) {
    if (r.outcome.status != sda::OutcomeStatus::exceeds_budget) return &r.outcome;
    if (job.budget <= r.budget) stopped = &r.outcome;
  }
  return stopped;
}

// A removal: the configuration to the bit and the object.
std::vector<double> key_of(const sda::Configuration& c, int active) {
  std::vector<double> key{static_cast<double>(active)};
  sda::append_exact(key, c);
  return key;
}

// Records every outcome the wrapped simulator returns.
class RecordingSimulator final : public sda::Simulator {
 public:
  RecordingSimulator(const sda::Simulator& inner, Recording& recorded)
      : inner_(inner), recorded_(recorded) {}
  sda::Outcome simulate(const sda::Job& job) const override {
    sda::Outcome out = inner_.simulate(job);
    const std::lock_guard<std::mutex> lock(mutex_);
    recorded_[key_of(job.configuration, job.active)].push_back({job.budget, out});
    return out;
  }
  sda::Outcome settle(const sda::Configuration& c) const override { return inner_.settle(c); }

 private:
  const sda::Simulator& inner_;
  Recording& recorded_;
  mutable std::mutex mutex_;
};

class ReplaySimulator final : public sda::Simulator {
 public:
  explicit ReplaySimulator(const Recording& recorded) : recorded_(recorded), synthetic_(1, 0.1, 0) {}
  sda::Outcome simulate(const sda::Job& job) const override {
    const sda::Outcome* recorded = answer(recorded_, job, key_of(job.configuration, job.active));
    if (!recorded) {
      ++synthetic_jobs_;
      return synthetic_.simulate(job);
    }
    sda::Outcome out = *recorded;
    out.job_id = job.id;
    return out;
  }
  sda::Outcome settle(const sda::Configuration& c) const override { return synthetic_.settle(c); }
  std::int64_t synthetic_jobs() const { return synthetic_jobs_; }

 private:
  const Recording& recorded_;
  sda::SyntheticSimulator synthetic_;
  mutable std::atomic<std::int64_t> synthetic_jobs_{0};
};

std::string order_of(const sda::Scene& scene, const sda::Plan& plan) {
  if (plan.ranked.empty()) return "(none)";
  std::string s;
  for (int i : plan.ranked[0].order) s += (s.empty() ? "" : " ") + scene.objects[i].name;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene_file = "scenes/benchmark/block12.yaml";
  double record_gap = 0.01, record_time = 300, replay_gap = 0, delay = 0.02, replay_time = 600;
  bool by_bound = false;
  std::vector<int> counts = {1, 2, 8, 64, 256, 1024};
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--scene") scene_file = value;
    else if (flag == "--record-gap") record_gap = std::stod(value);
    else if (flag == "--record-time") record_time = std::stod(value);
    else if (flag == "--gap") replay_gap = std::stod(value);
    else if (flag == "--time-limit") replay_time = std::stod(value);
    else if (flag == "--delay") delay = std::stod(value);
    else if (flag == "--speculation" && (value == "bound" || value == "visit")) by_bound = value == "bound";
    else {
      std::fprintf(stderr, "parallelism_benchmark: unknown flag or value: %s %s\n", flag.c_str(), value.c_str());
      return 2;
    }
  }
  const sda::Scene scene = sda::load_scene(scene_file);
  const sda::SimbodySimulator simbody(scene);
  const sda::LocalSimulator local(scene, simbody, simbody.settings());
  const sda::Configuration root = simbody.settle(sda::perceived_configuration(scene)).child;

  Recording recorded;
  {
    const RecordingSimulator recording(local, recorded);
    sda::PlannerSettings settings;
    settings.gap = record_gap;
    settings.time_limit = record_time;
    sda::ThreadPoolDispatcher dispatcher(recording, 2);
    sda::Planner planner(scene, dispatcher, settings);
    const auto start = Clock::now();
    const sda::Plan plan = planner.plan(root);
    std::printf("recorded %zu removals of %s in %.0f s (Simbody, --local, 2 threads, gap %g, %s)\n", recorded.size(),
                scene.name.c_str(), std::chrono::duration<double>(Clock::now() - start).count(), record_gap,
                std::string(sda::to_string(plan.status)).c_str());
  }
  std::printf("replay on a virtual farm: %.0f ms per job, gap %g, time limit %g virtual s, speculation by %s\n",
              delay * 1000, replay_gap, replay_time, by_bound ? "bound" : "visiting order");
  std::printf("%6s %10s %9s %7s %10s %9s %9s %11s %8s %9s %8s %10s  %s\n", "N", "virtual s", "job times", "first",
              "jobs run", "synthetic", "used", "efficiency", "useful", "limit", "ratio", "best", "best order");
  std::int64_t one_worker_used = 0;
  for (int n : counts) {
    const ReplaySimulator replay(recorded);
    sda::VirtualFarmDispatcher farm(replay, {n, 2, 0, delay});
    sda::PlannerSettings settings;
    settings.gap = replay_gap;
    settings.time_limit = replay_time;
    settings.clock = [&farm] { return farm.now(); };
    settings.speculation = by_bound ? sda::SpeculationOrder::bound : sda::SpeculationOrder::visit;
    sda::Planner planner(scene, farm, settings);
    const sda::Plan plan = planner.plan(root);
    const double wall = farm.now();
    const auto jobs = plan.statistics.simulations_run;
    const auto used = jobs - plan.statistics.simulations_unnecessary;
    if (n == 1) one_worker_used = used;
    const auto busy = [&](std::int64_t count) { return static_cast<double>(count) * delay / (n * wall); };
    // A proof of W simulations on N workers takes at least max(W / N, D) job times.
    const double depth = static_cast<double>(root.objects.size()) - 1;
    const double limit = std::max(static_cast<double>(one_worker_used) / n, depth);
    std::printf("%6d %10.2f %9.1f %7.1f %10lld %9lld %9lld %11.3f %8.3f %9.1f %8.2f %10.4f  %s\n", n, wall,
                wall / delay, plan.time_to_first_sequence / delay, static_cast<long long>(jobs),
                static_cast<long long>(replay.synthetic_jobs()), static_cast<long long>(used), busy(jobs), busy(used),
                limit, wall / delay / limit, plan.ranked.empty() ? 0.0 : plan.ranked[0].cost,
                order_of(scene, plan).c_str());
    std::fflush(stdout);
  }
}
