// Tests coordinator/farm/log_replay.h on LCM log files written here with lcm::LogFile, as
// lcm-logger writes them.
#include "coordinator/farm/log_replay.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <vector>

#include "common/farm/lcm_bus.h"
#include "common/farm/message_seal.h"
#include "common/farm/wire.h"
#include "sda/cache_entry_t.hpp"
#include "sda/plan_summary_t.hpp"
#include "sda/progress_t.hpp"

namespace sda {
namespace {

class LogWriter {
 public:
  explicit LogWriter(const std::string& path) : log_(path, "w") {}
  template <typename Message>
  void write(const char* channel, const Message& m) {
    std::vector<std::uint8_t> bytes = encode(m);
    lcm::LogEvent e;
    e.eventnum = next_;
    e.timestamp = 1000000 + 1000 * next_++;
    e.channel = channel;
    e.datalen = static_cast<int32_t>(bytes.size());
    e.data = bytes.data();
    log_.writeEvent(&e);
  }

 private:
  lcm::LogFile log_;
  int64_t next_ = 0;
};

Configuration two_objects() {
  Configuration c;
  c.objects = {0, 1};
  c.poses.resize(2);
  c.poses[1].position = {0.5, 0, 0};
  return c;
}

cache_entry_t entry(const Configuration& c, int active, OutcomeStatus status, double cost, const std::string& worker) {
  Outcome o;
  o.status = status;
  o.costs.weighted_swept_volume = cost;
  o.child = without(c, active);
  o.worker = worker;
  cache_entry_t m;
  m.farm_id = "sda";
  m.plan_id = "p";
  m.configuration = to_wire(c);
  m.active = active;
  m.outcome = to_wire(o, {"sda", "p", 0, 0}, worker);
  return m;
}

TEST(LogReplay, AStepIsTheCompleteOutcomeNotTheBudgetStoppedOne) {
  // The first removal was stopped at a budget on one worker and run to the end on another; the
  // plan used the complete outcome, so the replay shows that one.
  const std::string path = (std::filesystem::temp_directory_path() / "sda-log-replay-test.lcmlog").string();
  {
    LogWriter log(path);
    log.write(kCacheChannel, entry(two_objects(), 0, OutcomeStatus::exceeds_budget, 1.2, "worker-a"));
    log.write(kCacheChannel, entry(two_objects(), 0, OutcomeStatus::ok, 1.0004, "worker-b"));
    plan_summary_t summary;
    summary.farm_id = "sda";
    summary.plan_id = "p";
    summary.scene_name = "two";
    summary.object_names = {"a", "b"};
    summary.objects = {0, 1};
    summary.step_costs = {1.0004, 0};
    summary.num_steps = 2;
    summary.cost = 1.0004;
    summary.status = "time_limit";  // a farm stopped early: the replay must say so
    summary.lower_bound = 1.0;
    log.write(kPlanChannel, summary);
  }
  const Replay r = replay_log(path);
  std::remove(path.c_str());
  ASSERT_TRUE(r.finished);
  ASSERT_EQ(r.steps.size(), 2u);
  ASSERT_TRUE(r.steps[0].found);
  EXPECT_EQ(r.steps[0].outcome.status, OutcomeStatus::ok);
  EXPECT_EQ(r.steps[0].outcome.worker, "worker-b");
  EXPECT_FALSE(r.steps[1].simulated);
  EXPECT_EQ(r.status, "time_limit");
  EXPECT_EQ(r.lower_bound, 1.0);
  EXPECT_NE(replay_summary(r).find("the search stopped (time_limit) with a proven lower bound of 1.0000"),
            std::string::npos)
      << replay_summary(r);
}

TEST(LogReplay, APlanIdNotInTheLogNamesThePlansItHolds) {
  const std::string path = (std::filesystem::temp_directory_path() / "sda-log-replay-ids.lcmlog").string();
  {
    LogWriter log(path);  // a plan is named by its progress and its summary
    progress_t progress{};
    progress.farm_id = "sda";
    progress.plan_id = "p";
    log.write(kProgressChannel, progress);
    plan_summary_t summary{};
    summary.farm_id = "sda";
    summary.plan_id = "q";
    summary.status = "optimal";
    log.write(kPlanChannel, summary);
  }
  try {
    replay_log(path, "nonexistent");
    ADD_FAILURE() << "a plan id the log does not hold gave an empty replay";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no plan 'nonexistent' in this log; it holds p, q"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(replay_log(path, "q").plan_id, "q");
  std::remove(path.c_str());
}

// LCM writes its own self-test into every log: not the farm's, and not an intruder's.
TEST(LogReplay, LcmsSelfTestIsNotCountedAsUnauthenticated) {
  const std::string path = (std::filesystem::temp_directory_path() / "sda-log-replay-self.lcmlog").string();
  const FarmKey key = generate_farm_key();
  {
    lcm::LogFile log(path, "w");
    MessageSeal seal(key);
    plan_summary_t summary;
    summary.farm_id = "sda";
    summary.plan_id = "p";
    summary.num_steps = 0;
    summary.status = "optimal";
    const std::vector<std::uint8_t> sealed = seal.seal(kPlanChannel, encode(summary));
    std::vector<std::uint8_t> self_test(12, 0x2a);
    int64_t n = 0;
    for (const auto& [channel, bytes] : std::vector<std::pair<std::string, std::vector<std::uint8_t>>>{
             {"LCM_SELF_TEST", self_test}, {kPlanChannel, sealed}, {"LCM_SELF_TEST", self_test}}) {
      lcm::LogEvent e;
      e.eventnum = n;
      e.timestamp = 1000 * ++n;
      e.channel = channel;
      e.datalen = static_cast<int32_t>(bytes.size());
      e.data = const_cast<std::uint8_t*>(bytes.data());
      log.writeEvent(&e);
    }
  }
  const Replay r = replay_log(path, "", &key);
  std::remove(path.c_str());
  EXPECT_EQ(r.unauthenticated, 0);
  EXPECT_EQ(r.plan_id, "p");
}

}  // namespace
}  // namespace sda
