// Coordinator throughput on the work plane: sends --jobs jobs through a ZmqDispatcher to the
// sda-worker processes connected to --endpoint (started by scripts/bench-farm with
// --synthetic 0, so a job costs the worker microseconds), keeping every worker slot busy.
// Prints jobs/s and the round trip (submit → outcome) at p50 and p99.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "common/farm/farm_key.h"
#include "common/farm/scene_bundle.h"
#include "common/scene/scene_loader.h"
#include "coordinator/farm/zmq_dispatcher.h"

using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  std::string endpoint = "tcp://127.0.0.1:5600", scene_file = "scenes/examples/three_cartons.yaml", key_file;
  int jobs = 20000, workers = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--endpoint")
      endpoint = value;
    else if (flag == "--jobs")
      jobs = std::stoi(value);
    else if (flag == "--workers")
      workers = std::stoi(value);
    else if (flag == "--scene")
      scene_file = value;
    else if (flag == "--farm-key")
      key_file = value;
    else {
      std::fprintf(stderr, "farm_benchmark: unknown flag %s\n", flag.c_str());
      return 2;
    }
  }
  const sda::Scene scene = sda::load_scene(scene_file);
  sda::ZmqContext context;
  sda::WorkPlaneSettings settings{"sda", "bench"};
  if (!key_file.empty())
    settings.key = sda::farm_key_from(std::optional<std::string>(key_file));  // CURVE on the work plane
  sda::ZmqDispatcher dispatcher(context, endpoint, sda::bundle_scene(scene_file, scene), settings);

  sda::Job job;
  for (int i = 0; i < 3; ++i) {
    job.configuration.objects.push_back(i);
    job.configuration.poses.push_back(scene.objects[i].pose);
  }
  job.active = 0;
  std::map<std::int64_t, Clock::time_point> sent;
  std::vector<double> latency_us;
  std::int64_t next = 1;
  auto send_one = [&] {
    job.id = next++;
    sent[job.id] = Clock::now();
    dispatcher.submit(job);
  };
  // Warm-up: one job per slot until every worker has registered.
  while (dispatcher.workers() < workers) {
    send_one();
    const sda::Outcome o = dispatcher.wait_any();
    sent.erase(o.job_id);
  }
  const int window = std::max(2 * dispatcher.capacity(), 2);
  const auto start = Clock::now();
  int done = 0;
  const std::int64_t first = next;
  while (next - first < std::min(window, jobs)) send_one();
  while (done < jobs) {
    const sda::Outcome o = dispatcher.wait_any();
    const auto it = sent.find(o.job_id);
    if (it != sent.end()) {
      latency_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - it->second).count());
      sent.erase(it);
    }
    ++done;
    if (next - first < jobs) send_one();
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::sort(latency_us.begin(), latency_us.end());
  const auto pct = [&](double p) { return latency_us[static_cast<std::size_t>(p * (latency_us.size() - 1))]; };
  const sda::WorkPlaneCounters c = dispatcher.counters();
  std::printf(
      "%s workers %3d  slots %3d  jobs %d in %.2f s: %8.0f jobs/s, %.1f us per job, round trip p50 %.0f us, p99 %.0f us"
      "  (redone %lld, duplicates %lld)\n",
      key_file.empty() ? "plain" : "keyed", dispatcher.workers(), dispatcher.capacity(), jobs, seconds, jobs / seconds,
      1e6 * seconds / jobs, pct(0.5), pct(0.99), static_cast<long long>(c.requeued),
      static_cast<long long>(c.duplicates));
  return 0;
}
