// Tests common/util/enum_names.h, and that every enum of common/ reads its names both ways.
#include "common/util/enum_names.h"

#include <gtest/gtest.h>

#include "common/costs/cost_kind.h"
#include "common/search/engine_kind.h"
#include "common/search/job.h"

namespace sda {
namespace {

enum class Fruit { apple, pear, plum };
constexpr EnumNames<Fruit, 2> kFruitNames{{{Fruit::apple, "apple"}, {Fruit::pear, "pear"}}};

TEST(EnumNames, ANameReadsBothWaysAndWhatIsMissingIsSaid) {
  static_assert(name_of(kFruitNames, Fruit::pear) == "pear");
  EXPECT_EQ(name_of(kFruitNames, Fruit::apple), "apple");
  EXPECT_EQ(parse_name(kFruitNames, "pear"), Fruit::pear);
  EXPECT_EQ(name_of(kFruitNames, Fruit::plum), "?");  // not in the table
  EXPECT_EQ(parse_name(kFruitNames, "plum"), std::nullopt);
  EXPECT_EQ(parse_name(kFruitNames, "Pear"), std::nullopt);  // exact names only
  EXPECT_EQ(parse_name(kFruitNames, ""), std::nullopt);
}

template <class Enum, class Parse>
void expect_round_trip(std::initializer_list<Enum> all, Parse parse) {
  for (Enum e : all) {
    EXPECT_NE(to_string(e), "?");
    EXPECT_EQ(parse(to_string(e)), e) << to_string(e);
  }
}

TEST(EnumNames, EveryEnumeratorOfCommonHasAName) {
  expect_round_trip(
      {CostKind::pose_shift, CostKind::path_length, CostKind::swept_volume, CostKind::weighted_swept_volume},
      parse_cost_kind);
  expect_round_trip({EngineKind::simbody, EngineKind::mujoco}, parse_engine_kind);
  expect_round_trip({EngineChoice::simbody, EngineChoice::mujoco, EngineChoice::both}, parse_engine_choice);
  EXPECT_EQ(jobs_engine(EngineChoice::both), EngineKind::simbody);  // each job also runs on MuJoCo
  EXPECT_EQ(jobs_engine(EngineChoice::mujoco), EngineKind::mujoco);
  expect_round_trip({DropPolicy::finite, DropPolicy::infinite}, parse_drop_policy);
  for (OutcomeStatus s :
       {OutcomeStatus::ok, OutcomeStatus::exceeds_budget, OutcomeStatus::active_moved, OutcomeStatus::out_of_workspace,
        OutcomeStatus::planning_failure, OutcomeStatus::unstable_start, OutcomeStatus::simulation_failed,
        OutcomeStatus::gripper_blocked})
    EXPECT_NE(to_string(s), "?") << static_cast<int>(s);
}

}  // namespace
}  // namespace sda
