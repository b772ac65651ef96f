// Tests common/search/sampling_simulator.h and common/search/pose_sampling.h with a synthetic simulator whose
// cost is a known function of the poses it is given (no physics: this is about the statistics).
#include "common/search/sampling_simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <vector>

#include "common/search/pose_sampling.h"

namespace sda {
namespace {

// Synthetic: c = 1 + 10·|x of the first passive object|; fails (out_of_workspace) when that x
// is above fail_above. Records every configuration it simulates, and settles to where it is given.
class PoseCostSimulator final : public Simulator {
 public:
  double fail_above = 1e9;
  double drop_below = -1e9;      // with finite drops, x below it: the passive object falls (cost 2.5)
  int settles_that_rest = 1000;  // later settles report unstable_start
  mutable std::vector<Configuration> simulated;
  mutable int settles = 0;

  Outcome simulate(const Job& job) const override {
    std::lock_guard lock(mutex_);
    simulated.push_back(job.configuration);
    Outcome o;
    o.job_id = job.id;
    o.child = without(job.configuration, job.active);
    const double x = o.child.poses.front().position.x();
    o.costs.weighted_swept_volume = 1 + 10 * std::abs(x);
    o.costs.pose_shift = std::abs(x);
    if (x > fail_above) o.status = OutcomeStatus::out_of_workspace;
    if (job.drops == DropPolicy::finite && x < drop_below) {
      o.dropped = {{o.child.objects.front(), 0.1, 2.5, {}}};
      o.child = {};
      o.costs = {};
    }
    if (std::isfinite(job.budget) && o.costs.weighted_swept_volume > job.budget)
      o.status = OutcomeStatus::exceeds_budget;
    return o;
  }
  Outcome settle(const Configuration& c) const override {
    std::lock_guard lock(mutex_);
    ++settles;
    Outcome o;
    o.child = c;
    if (settles > settles_that_rest) {
      o.status = OutcomeStatus::unstable_start;
      o.message = "still moving";
    }
    return o;
  }

 private:
  mutable std::mutex mutex_;
};

Job two_object_job(int samples) {
  Job job;
  job.id = 7;
  job.configuration.objects = {0, 1};
  job.configuration.poses = {Pose{}, Pose{}};
  job.active = 0;
  job.sampling.samples = samples;
  job.sampling.noise = {0.01, 0.02};
  job.sampling.seed = 42;
  return job;
}

TEST(SamplingSimulator, OneSampleIsThePlainSimulation) {
  PoseCostSimulator inner;
  const SamplingSimulator sim(inner);
  const Outcome o = sim.simulate(two_object_job(1));
  ASSERT_EQ(inner.simulated.size(), 1u);
  EXPECT_EQ(inner.settles, 0);
  EXPECT_EQ(o.costs.weighted_swept_volume, 1.0);  // x = 0 exactly: nothing perturbed
}

TEST(SamplingSimulator, TheMeanIsOverTheGivenAndThePerturbedSamples) {
  PoseCostSimulator inner;
  const SamplingSimulator sim(inner);
  const Outcome o = sim.simulate(two_object_job(5));
  ASSERT_EQ(inner.simulated.size(), 5u);
  EXPECT_EQ(inner.settles, 4);                               // every perturbed copy is settled first
  EXPECT_EQ(inner.simulated[0].poses[1].position.x(), 0.0);  // the first sample is as given
  double sum = 0;
  for (const auto& c : inner.simulated) {
    sum += 1 + 10 * std::abs(c.poses[1].position.x());
    EXPECT_LT(c.poses[1].position.norm(), 0.06);  // 6 σ
  }
  EXPECT_DOUBLE_EQ(o.costs.weighted_swept_volume, sum / 5);
  EXPECT_GT(o.costs.weighted_swept_volume, 1.0);
  EXPECT_EQ(o.status, OutcomeStatus::ok);
  EXPECT_EQ(o.job_id, 7);
  EXPECT_EQ(o.child.poses[0].position.x(), 0.0);  // the child is the unperturbed sample's
}

TEST(SamplingSimulator, SamplesDependOnContentAndSeedNotOnTheJobId) {
  PoseCostSimulator a, b, c;
  Job job = two_object_job(4);
  const double first = SamplingSimulator(a).simulate(job).costs.weighted_swept_volume;
  job.id = 99;
  EXPECT_EQ(SamplingSimulator(b).simulate(job).costs.weighted_swept_volume, first);
  job.sampling.seed = 43;
  EXPECT_NE(SamplingSimulator(c).simulate(job).costs.weighted_swept_volume, first);
}

TEST(SamplingSimulator, AFailedSampleMakesTheMeanInfiniteButNotAHighQuantile) {
  PoseCostSimulator inner;
  inner.fail_above = 0.0;  // about half of the perturbed samples fail (x > 0), the given one not
  Job job = two_object_job(8);
  const Outcome mean = SamplingSimulator(inner).simulate(job);
  EXPECT_EQ(mean.status, OutcomeStatus::out_of_workspace) << mean.message;
  EXPECT_TRUE(has_infinite_cost(mean.status));

  PoseCostSimulator inner2;
  inner2.fail_above = 0.0;
  job.sampling.statistic = SampleStatistic::quantile;
  job.sampling.quantile = 1.0 / 8;  // the smallest sample: the unperturbed one, cost 1
  const Outcome low = SamplingSimulator(inner2).simulate(job);
  EXPECT_EQ(low.status, OutcomeStatus::ok) << low.message;
  EXPECT_EQ(low.costs.weighted_swept_volume, 1.0);
  EXPECT_EQ(inner2.simulated.size(), 8u);  // a quantile runs every sample
}

TEST(SamplingSimulator, WithFiniteDropsTheStatisticIsOfWholeStepCostsAndAFailedOneLosesNothing) {
  // Perturbed samples with x < 0 let the passive object fall (2.5); the given one (x = 0) does
  // not. The mean is over each sample's whole cost, falls included; the chosen sample is the
  // given one, so its passive cost carries the mean.
  PoseCostSimulator inner;
  inner.drop_below = 0.0;
  Job job = two_object_job(8);
  job.drops = DropPolicy::finite;
  const Outcome mean = SamplingSimulator(inner).simulate(job);
  ASSERT_EQ(mean.status, OutcomeStatus::ok) << mean.message;
  double sum = 0;
  int falls = 0;
  for (const Configuration& c : inner.simulated) {
    const double x = c.poses[1].position.x();
    sum += x < 0 ? 2.5 : 1 + 10 * std::abs(x);
    falls += x < 0;
  }
  ASSERT_GT(falls, 0);  // the seed makes some fall
  EXPECT_NEAR(mean.cost(CostKind::weighted_swept_volume), sum / 8, 1e-12);
  EXPECT_TRUE(mean.dropped.empty());  // the given sample's
  // With samples failing too (x > 0), the mean is infinite: a failed step reports no falls and
  // keeps the whole child, which the farm's checks require of it.
  PoseCostSimulator failing;
  failing.drop_below = 0.001;  // the given sample too: the chosen one has a fall
  failing.fail_above = 0.0;
  const Outcome failed = SamplingSimulator(failing).simulate(job);
  EXPECT_TRUE(has_infinite_cost(failed.status)) << failed.message;
  EXPECT_TRUE(failed.dropped.empty());
  EXPECT_EQ(failed.child.objects, std::vector<int>{1});
}

TEST(SamplingSimulator, PerturbedCopiesThatDoNotRestAreLeftOutOfTheStatistic) {
  // Of 4 perturbed copies only the first rests: the mean is over the given configuration and
  // that one (2 samples), not infinite, and the message says what was left out.
  PoseCostSimulator inner;
  inner.settles_that_rest = 1;
  const SamplingSimulator sim(inner);
  const Outcome o = sim.simulate(two_object_job(5));
  ASSERT_EQ(inner.simulated.size(), 2u);
  EXPECT_EQ(inner.settles, 4);
  EXPECT_EQ(o.status, OutcomeStatus::ok) << o.message;
  const double perturbed = 1 + 10 * std::abs(inner.simulated[1].poses[1].position.x());
  EXPECT_DOUBLE_EQ(o.costs.weighted_swept_volume, (1.0 + perturbed) / 2);
  EXPECT_NE(o.message.find("of 2 samples; 3 perturbed copies did not rest, left out"), std::string::npos) << o.message;
}

TEST(SamplingSimulator, AMeanAboveTheBudgetIsReportedAsExceedingIt) {
  PoseCostSimulator inner;
  Job job = two_object_job(4);
  const double mean = SamplingSimulator(inner).simulate(job).costs.weighted_swept_volume;
  PoseCostSimulator inner2;
  job.budget = (1 + mean) / 2;  // between 1 (the unperturbed sample) and the mean
  const Outcome o = SamplingSimulator(inner2).simulate(job);
  EXPECT_EQ(o.status, OutcomeStatus::exceeds_budget) << o.message;
  EXPECT_GT(o.costs.weighted_swept_volume, job.budget);
  PoseCostSimulator inner3;
  job.budget = mean * 1.01;
  EXPECT_EQ(SamplingSimulator(inner3).simulate(job).status, OutcomeStatus::ok);
}

TEST(PoseSampling, PerturbationsHaveTheStatedStandardDeviations) {
  // 4000 draws of N(0, σ): the sample σ is within 5 % of σ (its standard error is σ/√8000 ≈ 1 %).
  const PoseNoise noise{0.005, 2.0 * M_PI / 180};
  SeededRandom random(1);
  Configuration c;
  c.objects = {0};
  c.poses = {Pose{}};
  double position_sq = 0, angle_sq = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const Pose p = perturbed(c, noise, random).poses[0];
    position_sq += p.position.squaredNorm() / 3;
    const double angle = p.orientation.angularDistance(Eigen::Quaterniond::Identity());
    angle_sq += angle * angle;
  }
  EXPECT_NEAR(std::sqrt(position_sq / n), noise.position, 0.05 * noise.position);
  EXPECT_NEAR(std::sqrt(angle_sq / n), noise.rotation, 0.05 * noise.rotation);
}

TEST(PoseSampling, NoiseFlagsAreParsedOrRejectedWithTheReason) {
  const PoseNoise n = parse_pose_noise("0.005,2");
  EXPECT_DOUBLE_EQ(n.position, 0.005);
  EXPECT_DOUBLE_EQ(n.rotation, 2 * M_PI / 180);
  for (const char* bad : {"", "1", "1,", "a,b", "-1,2", "1,2,3", "nan,1"})
    EXPECT_THROW(parse_pose_noise(bad), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace sda
