// Tests coordinator/report/report_json.h: the pieces every report shares, and that text from a
// scene or an outcome cannot break the JSON it goes into.
#include "coordinator/report/report_json.h"

#include <gtest/gtest.h>

#include <limits>

namespace sda {
namespace {

TEST(ReportJson, AJudgedRemovalEscapesItsTextAndWritesInfinitiesAsNull) {
  Outcome o;
  o.status = OutcomeStatus::active_moved;
  o.message = "the \"box\" moved\n\\ 2 cm";
  o.costs.weighted_swept_volume = std::numeric_limits<double>::infinity();
  o.costs.pose_shift = 0.25;
  const JudgedRemoval r{"shelf \"A\", row 1", "can_1", o, CostKind::weighted_swept_volume, 1.5, false, 0.1};
  const std::string text = judged_removal_json(r).dump();
  // Whatever the text held, the JSON reads back to it.
  const nlohmann::json back = nlohmann::json::parse(text);
  EXPECT_EQ(back["scene"], "shelf \"A\", row 1");
  EXPECT_EQ(back["message"], "the \"box\" moved\n\\ 2 cm");
  EXPECT_EQ(back["status"], "active_moved");
  EXPECT_TRUE(back["value"].is_null());  // the infinite cost judged by
  EXPECT_TRUE(back["costs"]["weighted_swept_volume"].is_null());
  EXPECT_DOUBLE_EQ(back["costs"]["pose_shift"].get<double>(), 0.25);
  EXPECT_FALSE(back["accepted"].get<bool>());
}

TEST(ReportJson, StatisticsCarryThePapersNamesAndAddUp) {
  SearchStatistics s;
  s.full_tree = 15;
  s.root = 1;
  s.simulated = 6;
  s.bound = 3;
  s.active_moved = 2;
  s.known_subtree = 1;
  const nlohmann::ordered_json j = statistics_json(s);
  EXPECT_EQ(j["full_tree"], 15);
  EXPECT_EQ(j["cost_exceeds_existing_sequence"], 3);
  EXPECT_EQ(j["active_object_moved"], 2);
  EXPECT_EQ(j["pruned"], s.pruned());
  EXPECT_EQ(j["known_subtree"], 1);
}

// Every report records what produced it: the project's version and revision, both engines', the compiler.
TEST(ReportJson, VersionsNameTheBuild) {
  const nlohmann::ordered_json v = versions_json();
  for (const char* key : {"version", "git_revision", "simbody", "mujoco", "compiler", "build_type"}) {
    ASSERT_TRUE(v.contains(key)) << key << " in " << v.dump();
    EXPECT_FALSE(v[key].get<std::string>().empty()) << key;
  }
}

}  // namespace
}  // namespace sda
