// Tests coordinator/farm/farm_watch.h: what `sda farm status` makes of a control plane's messages.
#include "coordinator/farm/farm_watch.h"

#include <gtest/gtest.h>

#include <limits>

namespace sda {
namespace {

Heartbeat beat(const std::string& sender, SenderRole role, const std::string& plan = "") {
  Heartbeat m;
  m.header.farm_id = "sda";
  m.sender_id = sender;
  m.role = role;
  m.header.plan_id = plan;
  m.engine = "simbody";
  return m;
}

TEST(FarmWatch, APlanItsWorkersAndTheirFiguresAreShown) {
  FarmWatch watch("sda", 100.0);
  Heartbeat c = beat("lab1:42:coordinator", SenderRole::coordinator, "plan-a");
  c.busy = 3;
  watch.heard(c, 100.5);
  Heartbeat w = beat("lab2:7:worker", SenderRole::worker, "plan-a");
  w.threads = 8;
  w.busy = 5;
  w.jobs = 120;
  w.refused = 2;
  watch.heard(w, 100.6);
  Progress p;
  p.header.farm_id = "sda";
  p.header.plan_id = "plan-a";
  p.scene_name = "container-6";
  p.simulated = 40;
  p.pruned = 300;
  p.best_cost = 5.0;
  p.lower_bound = 4.0;  // gap (5 − 4) / 5 = 20 %
  p.elapsed = 12.5;
  watch.heard(p, 101.0);
  watch.counted("SDA_HEARTBEAT", 100);
  watch.counted("SDA_HEARTBEAT", 100);
  const auto j = watch.json(102.0);  // 2 s of listening: 1 heartbeat a second
  ASSERT_EQ(j["coordinators"].size(), 1u);
  EXPECT_EQ(j["coordinators"][0]["scene"], "container-6");
  EXPECT_EQ(j["coordinators"][0]["sender"], "lab1:42:coordinator");
  EXPECT_DOUBLE_EQ(j["coordinators"][0]["gap"].get<double>(), 0.2);
  ASSERT_EQ(j["workers"].size(), 1u);
  EXPECT_EQ(j["workers"][0]["host"], "lab2");
  EXPECT_EQ(j["workers"][0]["threads"], 8);
  EXPECT_EQ(j["workers"][0]["jobs"], 120);
  EXPECT_EQ(j["workers"][0]["refused"], 2);
  EXPECT_DOUBLE_EQ(j["channels"]["SDA_HEARTBEAT"]["per_s"].get<double>(), 1.0);
  const std::string table = watch.text(102.0);
  EXPECT_NE(table.find("container-6"), std::string::npos) << table;
  EXPECT_NE(table.find("20.0 %"), std::string::npos) << table;
}

TEST(FarmWatch, NoSequenceYetAndNoFiniteOrderAreShownApart) {
  // While it runs, a plan has no best sequence and a finite bound; a finished one may have
  // proven that no finite order exists (infinite bound). Neither has a gap.
  FarmWatch watch("sda", 0);
  Progress p;
  p.header = {"sda", "plan-b", 0, 0};
  p.lower_bound = 4.0;
  watch.heard(p, 1);
  auto j = watch.json(2);
  EXPECT_TRUE(j["coordinators"][0]["best_cost"].is_null());
  EXPECT_EQ(j["coordinators"][0]["lower_bound"], 4.0);
  EXPECT_TRUE(j["coordinators"][0]["gap"].is_null());
  PlanSummary done;
  done.header = {"sda", "plan-b", 1, 0};
  done.status = PlanStatus::optimal;
  done.lower_bound = std::numeric_limits<double>::infinity();
  watch.heard(done, 3);
  j = watch.json(4);
  EXPECT_TRUE(j["coordinators"][0]["best_cost"].is_null());
  EXPECT_TRUE(j["coordinators"][0]["lower_bound"].is_null());
  EXPECT_EQ(j["coordinators"][0]["finished"], "optimal");
  EXPECT_EQ(watch.coordinators().at("plan-b").lower_bound, std::numeric_limits<double>::infinity());
}

TEST(FarmWatch, OtherFarmsAreNotShown) {
  FarmWatch watch("sda", 0);
  Heartbeat other = beat("x:1:worker", SenderRole::worker);
  other.header.farm_id = "elsewhere";
  watch.heard(other, 1);
  EXPECT_TRUE(watch.empty());
}

TEST(FarmWatch, AFloodOfSendersAndLongNamesIsBounded) {
  // A stranger on a shared network can send heartbeats under any number of names: the watch
  // keeps 4,096 workers and shows 64 characters of each name.
  FarmWatch watch("", 0);
  for (int i = 0; i < 5000; ++i) watch.heard(beat(std::string(200, 'h') + std::to_string(i), SenderRole::worker), 1);
  EXPECT_EQ(watch.workers().size(), 4096u);
  EXPECT_EQ(watch.workers().begin()->second.sender.size(), 64u);
}

}  // namespace
}  // namespace sda
