// Tests worker/simulation/simulation_settings.h: the report's table of settings and setting one
// by its report name.
#include "worker/simulation/simulation_settings.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

namespace sda {
namespace {

double value_of(const std::vector<std::pair<std::string, double>>& table, const std::string& name) {
  const auto it = std::find_if(table.begin(), table.end(), [&](const auto& entry) { return entry.first == name; });
  if (it == table.end()) throw std::out_of_range(name + " is not in the table");
  return it->second;
}

TEST(SimulationSettings, EachEngineReportsItsOwnSettingsAndTheSharedOnes) {
  const SimulationSettings s;
  const auto simbody = settings_table(s, EngineKind::simbody);
  const auto mujoco = settings_table(s, EngineKind::mujoco);
  EXPECT_EQ(value_of(simbody, "transition_velocity_m_per_s"), s.transition_velocity);
  EXPECT_EQ(value_of(mujoco, "mujoco_timestep_s"), s.mujoco_timestep);
  EXPECT_EQ(value_of(simbody, "standoff_m"), s.standoff);
  EXPECT_EQ(value_of(mujoco, "standoff_m"), s.standoff);
  EXPECT_THROW(value_of(mujoco, "transition_velocity_m_per_s"), std::out_of_range);
  EXPECT_THROW(value_of(simbody, "mujoco_timestep_s"), std::out_of_range);
}

TEST(SimulationSettings, ASettingIsSetByItsReportNameAndShowsInTheTable) {
  SimulationSettings s;
  set_setting(s, "foundation_stiffness_pa", 3e7);
  set_setting(s, "can_sides", 24);
  set_setting(s, "mujoco_elliptic_cone", 0);
  EXPECT_EQ(s.foundation_stiffness, 3e7);
  EXPECT_EQ(s.can_sides, 24);
  EXPECT_FALSE(s.mujoco_elliptic_cone);
  EXPECT_EQ(value_of(settings_table(s, EngineKind::simbody), "can_sides"), 24);
}

TEST(SimulationSettings, AnUnknownNameOrAValueItsTypeCannotHoldIsRefusedAndChangesNothing) {
  SimulationSettings s;
  EXPECT_THROW(set_setting(s, "foundation_stiffness", 1), std::invalid_argument);  // the name lacks its unit
  EXPECT_THROW(set_setting(s, "can_sides", 18.5), std::invalid_argument);
  EXPECT_THROW(set_setting(s, "mujoco_elliptic_cone", 2), std::invalid_argument);
  const SimulationSettings defaults;
  EXPECT_EQ(s.can_sides, defaults.can_sides);
  EXPECT_EQ(s.mujoco_elliptic_cone, defaults.mujoco_elliptic_cone);
}

TEST(SimulationSettings, AScenesSettledSettingsComeFirstThenEachSetAndOnlyChangesAreRecorded) {
  Scene scene;
  scene.source = "pile.yaml";
  scene.settled_settings = {{"point_contact", 0}, {"point_spacing_m", 0.0125}};
  const SimulationSettings s = settings_for(scene, {"point_spacing_m=0.02"});
  EXPECT_FALSE(s.point_contact);
  EXPECT_EQ(s.point_spacing, 0.02);  // --set over the scene's
  // What a scene settled under them records: the two changed, nothing else.
  const auto changed = changed_settings(s);
  ASSERT_EQ(changed.size(), 2u);
  EXPECT_EQ(value_of(changed, "point_contact"), 0);
  EXPECT_EQ(value_of(changed, "point_spacing_m"), 0.02);
  EXPECT_TRUE(changed_settings(SimulationSettings{}).empty());

  scene.settled_settings = {{"point_contct", 1}};
  try {
    settings_for(scene);
    FAIL() << "an unknown setting in a scene was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pile.yaml: settled_settings.point_contct"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sda
