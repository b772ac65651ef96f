// Tests common/search/virtual_farm_dispatcher.h: N lanes on a virtual clock over a real simulator
// (here an instant one that names each job's object: the schedule, not physics, is under test).
#include "common/search/virtual_farm_dispatcher.h"

#include <gtest/gtest.h>

#include <atomic>
#include <ctime>
#include <thread>

#include "tests/doubles/settles_as_given.h"

namespace sda {
namespace {

// Answers at once, with the job's active object as its cost, and counts the calls.
class Instant final : public SettlesAsGiven {
 public:
  Outcome simulate(const Job& job) const override {
    ++calls;
    Outcome o;
    o.job_id = job.id;
    o.costs.weighted_swept_volume = job.active;
    return o;
  }
  mutable std::atomic<int> calls{0};
};

Job job(std::int64_t id, std::int64_t priority = 0) {
  Job j;
  j.id = id;
  j.active = static_cast<int>(id);
  j.configuration.objects = {static_cast<int>(id)};
  j.configuration.poses.resize(1);
  j.priority = priority;
  return j;
}

TEST(VirtualFarm, JobsTakeTheirTimeOnNLanesAndFinishInVirtualOrder) {
  // 10 jobs of 1 s (0.5 s each plus 0.5 s latency) on 4 lanes: lanes take 4, 4 and 2 jobs in
  // turn, so they finish at 1, 2 and 3 virtual seconds, whatever the real threads did.
  const Instant sim;
  VirtualFarmDispatcher farm(sim, {4, 2, 0.5, 0.5});
  for (int i = 1; i <= 10; ++i) farm.submit(job(i));
  std::vector<double> finished;
  std::vector<std::int64_t> ids;
  for (int i = 0; i < 10; ++i) {
    const Outcome o = farm.wait_any();
    finished.push_back(farm.now());
    ids.push_back(o.job_id);
  }
  EXPECT_EQ(finished, (std::vector<double>{1, 1, 1, 1, 2, 2, 2, 2, 3, 3}));
  EXPECT_EQ(ids, (std::vector<std::int64_t>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));  // equal finishes: first started
  const VirtualFarmFigures f = farm.figures();
  EXPECT_EQ(f.jobs, 10);
  EXPECT_DOUBLE_EQ(f.busy, 10.0);
  EXPECT_DOUBLE_EQ(f.busy_fraction(), 10.0 / (4 * 3));
  EXPECT_EQ(sim.calls, 10);
}

TEST(VirtualFarm, AFreeLaneTakesTheHighestPriorityFirst) {
  const Instant sim;
  VirtualFarmDispatcher farm(sim, {1, 1, 0, 1});
  farm.submit(job(1));  // takes the only lane at once
  farm.submit(job(2, 0));
  farm.submit(job(3, 5));
  farm.submit(job(4, 5));
  std::vector<std::int64_t> ids;
  for (int i = 0; i < 4; ++i) ids.push_back(farm.wait_any().job_id);
  EXPECT_EQ(ids, (std::vector<std::int64_t>{1, 3, 4, 2}));
  EXPECT_DOUBLE_EQ(farm.now(), 4.0);
}

TEST(VirtualFarm, AWaitCountsVirtualSecondsAndAStopDropsWhatIsOut) {
  // A 10 s job: a wait of 3 s returns nothing and moves the clock by 3 s; the outcome comes at 10.
  const Instant sim;
  VirtualFarmDispatcher farm(sim, {2, 1, 0, 10});
  farm.submit(job(1));
  EXPECT_FALSE(farm.wait_any_for(3));
  EXPECT_DOUBLE_EQ(farm.now(), 3.0);
  const std::optional<Outcome> o = farm.wait_any_for(100);
  ASSERT_TRUE(o);
  EXPECT_DOUBLE_EQ(farm.now(), 10.0);
  // Out on both lanes and one queued: abandon() drops all three; their outcomes never come.
  for (int i = 2; i <= 4; ++i) farm.submit(job(i));
  EXPECT_EQ(farm.abandon(), 3);
  EXPECT_FALSE(farm.wait_any_for(1));
  // Ids repeat from one plan to the next: a new job 2 is its own.
  farm.submit(job(2));
  EXPECT_EQ(farm.wait_any().job_id, 2);
  EXPECT_DOUBLE_EQ(farm.now(), 20.0);
}

// [s] of CPU time the calling thread has used.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

TEST(VirtualFarm, MeasuredTimeIsTheSimulationsOwnCpuTime) {
  // Without a fixed job time a job takes the CPU time its simulation used on its real thread:
  // what a worker of its own would take, however many processes share this machine's cores.
  class Computes final : public SettlesAsGiven {
   public:
    Outcome simulate(const Job& j) const override {
      const double start = thread_cpu_seconds();
      while (thread_cpu_seconds() - start < 0.05) {
      }
      Outcome o;
      o.job_id = j.id;
      return o;
    }
  } computes;
  VirtualFarmDispatcher farm(computes, {8, 2, 0.001, 0});
  for (int i = 1; i <= 8; ++i) farm.submit(job(i));
  for (int i = 0; i < 8; ++i) farm.wait_any();
  // 8 lanes run the 8 at once: one job time, 50 ms of computing and what the loop overran, plus 1 ms.
  EXPECT_GE(farm.now(), 0.051);
  EXPECT_LT(farm.now(), 0.2);
  EXPECT_GE(farm.figures().real_time, 0.2 - 0.01);  // 2 real threads: four rounds of at least 50 ms
  // Waiting is not simulating: a job that sleeps 50 ms takes (nearly) no virtual time.
  class Sleeps final : public SettlesAsGiven {
   public:
    Outcome simulate(const Job& j) const override {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      Outcome o;
      o.job_id = j.id;
      return o;
    }
  } sleeps;
  VirtualFarmDispatcher idle(sleeps, {8, 2, 0.001, 0});
  for (int i = 1; i <= 8; ++i) idle.submit(job(i));
  for (int i = 0; i < 8; ++i) idle.wait_any();
  EXPECT_LT(idle.now(), 0.02);
  EXPECT_GE(idle.figures().real_time, 0.2 - 0.01);
}

TEST(VirtualFarm, ImpossibleSettingsAreRefused) {
  const Instant sim;
  EXPECT_THROW(VirtualFarmDispatcher(sim, {0, 2, 0, 0}), std::invalid_argument);
  EXPECT_THROW(VirtualFarmDispatcher(sim, {4, 0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(VirtualFarmDispatcher(sim, {4, 2, -1, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace sda
