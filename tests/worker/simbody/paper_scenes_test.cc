// The paper's four experimental scenes (scenes/logistics, scenes/supermarket) and the shelves
// that need more grasps than the paper's, on real Simbody: they rest as written, and a plan from
// the exact perception takes every object that rests on, or stands in front of, another before
// that other — what a person does.
#include <gtest/gtest.h>

#include <algorithm>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "common/scene/scene_loader.h"
#include "common/search/perceived_configuration.h"
#include "common/search/thread_pool_dispatcher.h"
#include "coordinator/search/planner.h"
#include "worker/simbody/simbody_simulator.h"

namespace sda {
namespace {

struct PaperScene {
  std::string file;
  // (first, then): `first` rests on `then` or blocks the gripper's way to it, so a person takes
  // `first` first. Worked out from each file's geometry (see its comments).
  std::vector<std::pair<std::string, std::string>> before;
};

const std::vector<PaperScene> kScenes = {
    // 3 stands in front of 0, 2 in front of 1: a back carton's face is reached through them.
    {"scenes/logistics/scene1.yaml", {{"3", "0"}, {"2", "1"}}},
    // 1 lies across 0 and 2; 3 sits on 1.
    {"scenes/logistics/scene2.yaml", {{"1", "0"}, {"1", "2"}, {"3", "1"}}},
    // Can 1 stands in front of the box 0.
    {"scenes/supermarket/scene3.yaml", {{"1", "0"}}},
    // Box 1 lies partly on box 0.
    {"scenes/supermarket/scene4.yaml", {{"1", "0"}}},
    // Shelves the paper's two grasps could not clear. The cereal box comes out over the lying
    // can, the juice through the standing can.
    {"scenes/supermarket/lying_can.yaml", {{"lying_can", "cereal"}, {"standing_can", "juice"}}},
    // The bottle (8 cm across) does not fit between two cans 9 cm apart centre to centre.
    {"scenes/supermarket/bottle_behind_cans.yaml", {{"middle_can", "bottle"}}},
    // A cereal box leans on another, which stands against the back panel.
    {"scenes/supermarket/tipped.yaml", {{"leaning", "standing"}}},
};

// gtest prints a parameter it cannot print as its bytes, addresses included, into every test's
// ctest name; the file says which scene it is.
void PrintTo(const PaperScene& scene, std::ostream* os) { *os << scene.file; }

Scene load(const std::string& file) { return load_scene(std::string(SDA_SOURCE_DIR) + "/" + file); }

class PaperScenes : public ::testing::TestWithParam<PaperScene> {};

TEST_P(PaperScenes, RestAsWritten) {
  // Every object is placed in contact with its supports, so gravity has nothing to do but
  // compress the contacts: well under 5 mm each (the contact stiffness gives ≈ 0.1–1 mm).
  const Scene scene = load(GetParam().file);
  ASSERT_EQ(scene.objects.size(), 4u);
  const SimbodySimulator simulator(scene);
  const Outcome rest = simulator.settle(perceived_configuration(scene));
  ASSERT_EQ(rest.status, OutcomeStatus::ok) << rest.message;
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    EXPECT_LT((rest.child.poses[i].position - scene.objects[i].pose.position).norm(), 0.005) << scene.objects[i].name;
}

TEST_P(PaperScenes, TheBestSequenceTakesWhatRestsOnOrBlocksAnObjectFirst) {
  const Scene scene = load(GetParam().file);
  const SimbodySimulator simulator(scene);
  const Outcome rest = simulator.settle(perceived_configuration(scene));
  ASSERT_EQ(rest.status, OutcomeStatus::ok) << rest.message;
  ThreadPoolDispatcher dispatcher(simulator, 2);
  PlannerSettings settings;
  settings.top_k = 1;
  const Plan plan = Planner(scene, dispatcher, settings).plan(rest.child);
  ASSERT_FALSE(plan.ranked.empty()) << "no finite removal order";
  const std::vector<int>& order = plan.ranked[0].order;
  auto position = [&](const std::string& name) {
    return std::find(order.begin(), order.end(), scene.object_index(name)) - order.begin();
  };
  std::string sequence;
  for (int i : order) sequence += scene.objects[i].name + " ";
  for (const auto& [first, then] : GetParam().before)
    EXPECT_LT(position(first), position(then)) << first << " should go before " << then << "; plan: " << sequence;
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperScenes, ::testing::ValuesIn(kScenes), [](const auto& param) {
  // The file's stem: scene1 … scene4, lying_can, bottle_behind_cans.
  const std::string& file = param.param.file;
  const auto slash = file.rfind('/') + 1;
  return file.substr(slash, file.rfind('.') - slash);
});

}  // namespace
}  // namespace sda
