// Tests apps/cli/plan_service.h, sda serve's core, on real MuJoCo: a request is answered as the
// embedded policy decides, a later one of the same scene reuses the earlier outcomes, and every
// bad request is an error reply naming its problem while the service goes on.
#include "apps/cli/plan_service.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "apps/cli/plan_run.h"
#include "common/farm/scene_bundle.h"
#include "common/scene/scene_loader.h"
#include "common/search/thread_pool_dispatcher.h"
#include "coordinator/policy/policy.h"

namespace sda::cli {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kCartons = std::string(SDA_SOURCE_DIR) + "/scenes/examples/three_cartons.yaml";
const std::string kStacks = std::string(SDA_TEST_DATA_DIR) + "/two_stacks.yaml";

class Service : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("plan_service_test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  ServiceOptions options(std::size_t max_scenes = 64) {
    ServiceOptions o;
    o.workers = 2;
    o.planner_vm = parse_planner_flags({"--engine", "mujoco"}, o.planner);
    o.scene_dir = dir_;
    o.max_scenes = max_scenes;
    return o;
  }
  static PlanRequest ask(const std::string& file, bool with_scene, const std::string& id = "r") {
    const SceneBundle bundle = bundle_scene(file, load_scene(file));
    PlanRequest r;
    r.header.plan_id = id;
    r.client_id = "test";
    r.scene_hash = bundle.hash;
    if (with_scene) r.scene = bundle;
    return r;
  }
  static std::vector<std::string> names(const PlanReply& reply) {
    std::vector<std::string> out;
    for (const auto& c : reply.choices) out.push_back(c.object);
    return out;
  }
  std::filesystem::path dir_;
};

TEST_F(Service, ItAnswersAsTheEmbeddedPolicyDecidesAndASecondRequestReusesTheFirstsOutcomes) {
  PlanService service(options());
  const PlanReply first = service.answer(ask(kCartons, true, "first"));
  ASSERT_EQ(first.status, PlanReply::Status::planned) << first.error;
  EXPECT_EQ(first.header.plan_id, "first");
  EXPECT_EQ(first.engine, "mujoco");

  // The embedded sda policy on the same settled scene, as sda execute would ask it.
  PlannerFlags flags;
  const auto vm = parse_planner_flags({"--engine", "mujoco"}, flags);
  const PlanRun run(kCartons, vm, flags);
  ThreadPoolDispatcher dispatcher(run.stack, 2);
  const auto policy = make_policy(PolicyKind::sda, {&run.scene, &dispatcher, run.settings, 0, true});
  const Decision d = policy->decide(run.settle_root().child, true);
  std::vector<std::string> preference, order;
  for (int object : d.preference) preference.push_back(run.scene.objects[object].name);
  for (int object : d.order) order.push_back(run.scene.objects[object].name);
  EXPECT_EQ(names(first), preference);
  ASSERT_EQ(first.order.size(), order.size());
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(first.order[i].object, order[i]);
  // Pulling a lower carton drops what is above it: a person, and the plan, take the top first.
  EXPECT_EQ(first.choices.front().object, "top");
  EXPECT_FALSE(first.choices.front().grasp.empty());
  EXPECT_EQ(first.plan_status, PlanStatus::optimal);
  EXPECT_EQ(first.gap, 0);
  EXPECT_GT(first.simulations, 0);
  EXPECT_EQ(first.reused, 0);

  // The same perception by hash alone: every outcome it needs is one the first simulated.
  const PlanReply second = service.answer(ask(kCartons, false, "second"));
  ASSERT_EQ(second.status, PlanReply::Status::planned) << second.error;
  EXPECT_EQ(names(second), names(first));
  EXPECT_EQ(second.simulations, 0);
  EXPECT_GE(second.reused, first.simulations);
}

TEST_F(Service, APerceptionWithoutAnObjectPlansTheObjectsItNames) {
  PlanService service(options());
  PlanRequest r = ask(kCartons, true);
  const Scene scene = load_scene(kCartons);
  for (const auto& object : scene.objects)
    if (object.name != "top") r.perceived.emplace_back(object.name, object.pose);
  const PlanReply reply = service.answer(r);
  ASSERT_EQ(reply.status, PlanReply::Status::planned) << reply.error;
  // With the top carton gone the middle one is on top: taken first, as before.
  EXPECT_THAT(names(reply), ElementsAre("middle", "bottom"));
}

TEST_F(Service, EachBadRequestIsAnErrorNamingItsProblemAndTheServiceGoesOn) {
  PlanService service(options());
  ServiceOptions with_limit = options();
  with_limit.planner_vm = parse_planner_flags({"--engine", "mujoco", "--time-limit", "4"}, with_limit.planner);
  PlanService limited(with_limit);
  struct Case {
    const char* name;
    PlanRequest request;
    const char* error;
    bool limited = false;
  };
  std::vector<Case> cases;
  cases.push_back({"a scene never sent", ask(kCartons, false), kUnknownScene});
  {
    PlanRequest r = ask(kCartons, true);
    r.scene_hash = "0123456789abcdef";
    cases.push_back({"a hash that is not the scene's", r, "is not the hash of the scene sent with it"});
  }
  {
    PlanRequest r = ask(kCartons, true);
    r.perceived = {{"lid", Pose{}}};
    cases.push_back({"an object the scene lacks", r, "object_names: 'lid' is not an object of scene three-cartons"});
  }
  {
    PlanRequest r = ask(kCartons, true);
    r.policy = "cleverest";
    cases.push_back({"a policy there is not", r, "not 'cleverest'"});
  }
  {
    PlanRequest r = ask(kCartons, true);
    r.engine = "bullet";
    cases.push_back({"an engine there is not", r, "engine must be simbody or mujoco, not 'bullet'"});
  }
  {
    PlanRequest r = ask(kCartons, true);
    const auto at = r.scene->yaml.find("mass: 4.0");
    ASSERT_NE(at, std::string::npos);
    r.scene->yaml.replace(at, 9, "mass: -4.0");
    r.scene->hash = content_hash(*r.scene);
    r.scene_hash = r.scene->hash;
    cases.push_back({"a scene that does not load", r, "mass"});
  }
  {
    PlanRequest r = ask(kCartons, true);
    r.time_limit = 3600;  // an hour's search would hold up every other client
    cases.push_back({"more time than the service allows", r, "over this service's own limit of 4", true});
  }
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const PlanReply reply = (c.limited ? limited : service).answer(c.request);
    EXPECT_EQ(reply.status, PlanReply::Status::error);
    EXPECT_THAT(reply.error, HasSubstr(c.error));
    EXPECT_EQ(reply.client_id, "test");
  }
  const PlanReply good = service.answer(ask(kCartons, true));
  EXPECT_EQ(good.status, PlanReply::Status::planned) << good.error;
}

TEST_F(Service, TheLeastRecentlySentSceneGoesPastTheCapAndIsAskedForAgain) {
  PlanService service(options(1));
  ASSERT_EQ(service.answer(ask(kCartons, true)).status, PlanReply::Status::planned);
  ASSERT_EQ(service.answer(ask(kStacks, true)).status, PlanReply::Status::planned);
  EXPECT_EQ(service.scenes(), 1u);
  const PlanReply gone = service.answer(ask(kCartons, false));
  EXPECT_EQ(gone.status, PlanReply::Status::error);
  EXPECT_THAT(gone.error, StartsWith(kUnknownScene));
  EXPECT_EQ(service.answer(ask(kCartons, true)).status, PlanReply::Status::planned);
}

}  // namespace
}  // namespace sda::cli
