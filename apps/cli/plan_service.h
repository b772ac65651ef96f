// The planning service's core (sda serve): a request in, its reply out, no transport. Each
// (scene, engine, policy, limits) it is asked about keeps its policy between requests, so that
// sda's search preloads every outcome of the earlier ones (a warm cache), and its scene stays
// unpacked; the least recently asked goes past `max_served`.
#pragma once

#include <atomic>
#include <boost/program_options.hpp>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <list>
#include <map>
#include <memory>
#include <string>

#include "apps/cli/planner_flags.h"
#include "common/farm/service_plane.h"
#include "common/search/job_dispatcher.h"
#include "coordinator/search/planner.h"

namespace sda::cli {

class PlanRun;

struct ServiceOptions {
  int workers = 1;  // simulator threads per request
  // The service's own planner flags (sda serve's): every request's, but for the policy, time
  // limit, gap and engine a request may name.
  PlannerFlags planner;
  boost::program_options::variables_map planner_vm;
  std::filesystem::path scene_dir;               // where sent scenes are unpacked, one folder per hash
  std::size_t max_served = 8;                    // (scene, engine, policy, limits) kept warm
  std::size_t max_scenes = 64;                   // scenes kept unpacked
  const std::atomic<bool>* interrupt = nullptr;  // stops a search under way (PlannerSettings::interrupt)
  // Where a served context's jobs go, made once per context: empty, its own `workers` simulator
  // threads (or a virtual farm over them); sda serve --bind gives a farm's work plane. May
  // change `settings` (a virtual farm's clock), which outlive the dispatcher.
  std::function<std::unique_ptr<JobDispatcher>(const PlanRun& run, PlannerSettings& settings)> dispatcher;
};

class PlanService {
 public:
  explicit PlanService(ServiceOptions options);
  ~PlanService();
  PlanService(const PlanService&) = delete;
  PlanService& operator=(const PlanService&) = delete;

  // The reply to `request`; never throws: what is wrong with it is an error reply naming it.
  // `progress` hears sda's search about once a second (may be empty).
  PlanReply answer(const PlanRequest& request, const std::function<void(const PlanProgress&)>& progress = {});

  std::size_t scenes() const { return scenes_.size(); }

 private:
  struct Served;
  PlanReply plan(const PlanRequest& request, const std::function<void(const PlanProgress&)>& progress);
  // The scene, unpacked and loaded once when it is sent; throws std::runtime_error for a scene
  // not sent.
  const Scene& scene_of(const PlanRequest& request);
  Served& served(const PlanRequest& request, const Scene& scene);

  ServiceOptions options_;
  std::map<std::string, Scene> scenes_;        // by hash
  std::list<std::string> scene_order_;         // hashes, least recently sent first
  std::list<std::unique_ptr<Served>> served_;  // most recently asked first
};

}  // namespace sda::cli
