// Tests common/scene/drop_cost.h: where a fallen object comes to rest (on its flattest side),
// how far its centre falls, and the cost of the energy it releases (docs/costs.md#drops).
#include "common/scene/drop_cost.h"

#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"

namespace sda {
namespace {

// A 2 kg carton of fragility 3, a floor for falls at z = -0.5, 9.81 J per unit of cost.
Scene carton_scene() {
  return parse_scene(R"(name: drops
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
workspace: {min: [-1, -1, 0], max: [1, 1, 1]}
access: {direction: [-1, 0, 0]}
drops: {floor: -0.5, reference_energy: 9.81}
objects:
  - {name: carton, box: {size: [0.4, 0.3, 0.2]}, mass: 2, fragility: 3, pose: {xyz: [0, 0, 0.1]}}
)",
                     "inline.yaml", SDA_TEST_DATA_DIR);
}

TEST(DropCost, AnObjectRestsOnItsFlattestSide) {
  EXPECT_DOUBLE_EQ(resting_height(BoxShape{{0.4, 0.3, 0.2}}), 0.1);
  EXPECT_DOUBLE_EQ(resting_height(CylinderShape{0.05, 0.3}), 0.05);  // a can rolls onto its side
  EXPECT_DOUBLE_EQ(resting_height(CylinderShape{0.2, 0.1}), 0.05);   // a disc lies flat
}

TEST(DropCost, TheCentreFallsToItsRestingHeightAboveTheDropFloorAndNeverUp) {
  const Scene scene = carton_scene();
  EXPECT_NEAR(fall_height(scene, 0.1, 0.1), 0.5, 1e-12);  // from z = 0.1 to −0.5 + 0.1
  EXPECT_EQ(fall_height(scene, 0.1, -0.45), 0);           // already below where it would rest
}

TEST(DropCost, AFallCostsItsEnergyOverTheReferenceTimesItsFragility) {
  // 3 · (max(1, threshold 2) + 2 kg · 9.81 · 0.5 m / 9.81 J) = 3 · (2 + 1) = 9.
  const Scene scene = carton_scene();
  EXPECT_NEAR(drop_cost(scene, 0, 0.5), 9.0, 1e-12);
  EXPECT_NEAR(drop_cost(scene, 0, 0), 6.0, 1e-12);  // a fall of nothing is still significant
}

}  // namespace
}  // namespace sda
