// Tests worker/simulation/pile_dispatcher.h: one pile's jobs through another dispatcher (here
// simulator threads standing in for a farm's work plane) go out with the other piles as their
// context, and the outcomes coming back are checked by the pile's certificate.
#include "worker/simulation/pile_dispatcher.h"

#include <gtest/gtest.h>

#include <mutex>

#include "common/search/perceived_configuration.h"
#include "common/search/thread_pool_dispatcher.h"
#include "tests/doubles/settles_as_given.h"
#include "tests/worker/simulation/locality_scenes.h"

namespace sda {
namespace {

// A test double, not physics: removing any object moves `moved` to `to`, and every job's
// context is kept for the test to read.
class MovesOneObject final : public SettlesAsGiven {
 public:
  MovesOneObject(int moved, Eigen::Vector3d to) : moved_(moved), to_(to) {}
  Outcome simulate(const Job& job) const override {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      contexts_.push_back(job.context.objects);
    }
    Outcome o = removed(job);
    for (std::size_t i = 0; i < o.child.objects.size(); ++i)
      if (o.child.objects[i] == moved_) o.child.poses[i].position = to_;
    return o;
  }
  std::vector<std::vector<int>> contexts() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return contexts_;
  }

 private:
  int moved_;
  Eigen::Vector3d to_;
  mutable std::mutex mutex_;
  mutable std::vector<std::vector<int>> contexts_;
};

// The box and the panel leaning on it are one pile, the cube (y 0.28-0.38) another.
struct PanelAndCube {
  Scene scene = panel_dragged_past_a_cube(0.33);
  Configuration root = perceived_configuration(scene);
  int box = scene.object_index("box"), panel = scene.object_index("panel"), cube = scene.object_index("cube");
  Job removing_the_box() const {
    Job job;
    job.id = 7;
    job.configuration = restricted(root, {box, panel});
    job.active = box;
    return job;
  }
};

TEST(PileDispatcher, JobsGoOutWithTheOtherPilesAsTheirContext) {
  const PanelAndCube s;
  const MovesOneObject simulator(s.panel, {0.6, 0.1754, 0.2441});  // the panel stays where it leans
  ThreadPoolDispatcher threads(simulator, 1);
  PileDispatcher pile(threads, s.scene, restricted(s.root, {s.cube}));
  pile.submit(s.removing_the_box());
  const Outcome out = pile.wait_any();
  EXPECT_EQ(out.job_id, 7);
  ASSERT_EQ(simulator.contexts().size(), 1u);
  EXPECT_EQ(simulator.contexts()[0], std::vector<int>{s.cube});
  EXPECT_TRUE(pile.independent()) << pile.breach();
  EXPECT_EQ(pile.capacity(), 1);
}

TEST(PileDispatcher, AnOutcomeThatReachesAnotherPileBreaksTheCertificate) {
  // The panel ends at y 0.33, on the cube's place: it travelled within reach of the other pile.
  const PanelAndCube s;
  const MovesOneObject simulator(s.panel, {0.1, 0.33, 0.25});
  ThreadPoolDispatcher threads(simulator, 1);
  PileDispatcher pile(threads, s.scene, restricted(s.root, {s.cube}));
  pile.submit(s.removing_the_box());
  pile.wait_any();
  EXPECT_FALSE(pile.independent());
  EXPECT_NE(pile.breach().find("removing 'box' moved 'panel' within reach of 'cube' of another pile"),
            std::string::npos)
      << pile.breach();
}

}  // namespace
}  // namespace sda
