// Generated piles, on real MuJoCo: the file loads, the pile rests, the seed fixes it, and it is messy.
#include "worker/generator/pile_generator.h"

#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"
#include "common/scene/scene_writer.h"
#include "common/search/perceived_configuration.h"
#include "worker/engines/engines.h"

namespace sda {
namespace {

PileRequest request(PileKind kind, int objects, std::uint64_t seed) {
  PileRequest r;
  r.kind = kind;
  r.objects = objects;
  r.seed = seed;
  return r;
}

class Generated : public ::testing::TestWithParam<PileKind> {};

TEST_P(Generated, LoadsAndRestsWhereItWasWritten) {
  const GeneratedPile pile = generate_pile(request(GetParam(), 6, 11));
  const Scene scene = parse_scene(scene_yaml(pile.scene), "generated.yaml", ".");  // throws on any problem
  ASSERT_EQ(scene.objects.size(), 6u);
  EXPECT_EQ(scene.settled_with, "mujoco");  // the request's engine, which every command then defaults to
  // At rest: settling the file's poses again moves nothing by more than the creep of a resting
  // pile (the poses are written to the micrometre; contact settles by well under 2 mm).
  const auto simulator = make_simulator(EngineKind::mujoco, scene);
  const Outcome settled = simulator->settle(perceived_configuration(scene));
  ASSERT_EQ(settled.status, OutcomeStatus::ok) << settled.message;
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    EXPECT_LT((settled.child.poses[i].position - scene.objects[i].pose.position).norm(), 0.002)
        << scene.objects[i].name;
}

TEST_P(Generated, TheSameSeedGivesTheSameFileAndAnotherSeedAnother) {
  const std::string a = scene_yaml(generate_pile(request(GetParam(), 5, 3)).scene);
  EXPECT_EQ(a, scene_yaml(generate_pile(request(GetParam(), 5, 3)).scene));
  EXPECT_NE(a, scene_yaml(generate_pile(request(GetParam(), 5, 4)).scene));
}

TEST_P(Generated, PilesAreMessy) {
  // Over a few seeds, objects come to rest leaning or tipped over, and on top of others: half
  // of the drops start tumbled, and a pile of eight does not fit on the floor or one board row.
  PileShape total;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const PileShape s = generate_pile(request(GetParam(), 8, seed)).shape;
    total.leaning += s.leaning;
    total.tipped += s.tipped;
    total.stacked += s.stacked;
  }
  EXPECT_GT(total.tipped, 0);
  EXPECT_GT(total.stacked, 0);
  if (GetParam() == PileKind::container) {
    EXPECT_GT(total.leaning, 0);  // cartons lean on cartons
  }
}

INSTANTIATE_TEST_SUITE_P(Kinds, Generated, ::testing::Values(PileKind::container, PileKind::shelf),
                         [](const auto& kind) { return std::string(to_string(kind.param)); });

TEST(Generate, AskingForMoreThanFitsSaysSo) {
  EXPECT_THROW(generate_pile(request(PileKind::container, 0, 1)), std::invalid_argument);
  EXPECT_THROW(generate_pile(request(PileKind::shelf, 41, 1)), std::invalid_argument);
}

TEST(SceneYaml, APaperSceneReadsBackAsItWas) {
  const Scene scene = load_scene(std::string(SDA_SOURCE_DIR) + "/scenes/supermarket/scene3.yaml");
  const Scene again = parse_scene(scene_yaml(scene), "again.yaml", ".");
  ASSERT_EQ(again.objects.size(), scene.objects.size());
  EXPECT_EQ(again.name, scene.name);
  EXPECT_EQ(again.environment.size(), scene.environment.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    EXPECT_EQ(again.objects[i].name, scene.objects[i].name);
    EXPECT_DOUBLE_EQ(again.objects[i].mass, scene.objects[i].mass);
    EXPECT_LT((again.objects[i].pose.position - scene.objects[i].pose.position).norm(), 1e-6);
    EXPECT_LT(again.objects[i].pose.orientation.angularDistance(scene.objects[i].pose.orientation), 1e-8);
  }
  EXPECT_EQ(again.workspace.max, scene.workspace.max);
  EXPECT_EQ(again.planner.weights, scene.planner.weights);
  ASSERT_TRUE(scene.drops.floor);  // the shop's floor, below the workspace
  EXPECT_EQ(again.drops.floor, scene.drops.floor);
}

TEST(SceneYaml, FragilityAndTheDropSettingsReadBack) {
  Scene scene = load_scene(std::string(SDA_SOURCE_DIR) + "/scenes/examples/three_cartons.yaml");
  EXPECT_EQ(scene_yaml(scene).find("drops:"), std::string::npos);  // defaults are not written
  scene.objects[1].fragility = 2.5;
  scene.drops.reference_energy = 30;
  const Scene again = parse_scene(scene_yaml(scene), "again.yaml", ".");
  EXPECT_EQ(again.objects[0].fragility, 1.0);
  EXPECT_EQ(again.objects[1].fragility, 2.5);
  EXPECT_EQ(again.drops.reference_energy, 30.0);
  EXPECT_FALSE(again.drops.floor);
}

}  // namespace
}  // namespace sda
