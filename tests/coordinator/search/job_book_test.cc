// Tests coordinator/search/job_book.h on a real thread pool and the synthetic simulator.
#include "coordinator/search/job_book.h"

#include <gtest/gtest.h>

#include "common/search/thread_pool_dispatcher.h"
#include "worker/synthetic/synthetic_simulator.h"

namespace sda {
namespace {

Job removal_of(int active) {
  Job job;
  job.configuration = synthetic_configuration(4);
  job.active = active;
  return job;
}

// Waits until `job` has arrived, showing every arrival to `seen`.
void receive_until(JobBook& book, std::int64_t job, std::vector<std::int64_t>& seen) {
  for (int i = 0; i < 1000 && !book.arrived(job); ++i)
    book.receive(1.0, [&](const Outcome& o) { seen.push_back(o.job_id); });
  ASSERT_TRUE(book.arrived(job));
}

TEST(JobBook, NumbersJobsAndKeepsEachOutcomeUntilTheSearchTakesIt) {
  const SyntheticSimulator sim(7);
  ThreadPoolDispatcher pool(sim, 2);
  JobBook book(pool);
  const std::int64_t a = book.submit(removal_of(0)), b = book.submit(removal_of(1));
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 2);
  EXPECT_EQ(book.in_flight(), 2);
  EXPECT_FALSE(book.lanes_idle());  // two threads, two jobs
  std::vector<std::int64_t> seen;
  receive_until(book, a, seen);
  receive_until(book, b, seen);
  EXPECT_EQ(seen.size(), 2u);  // each shown once, as it came
  EXPECT_EQ(book.in_flight(), 0);
  EXPECT_EQ(book.take(b).job_id, b);
  EXPECT_FALSE(book.arrived(b));
  EXPECT_EQ(book.take(a).job_id, a);
  EXPECT_THROW(book.take(a), std::logic_error);  // taken already
  EXPECT_EQ(book.run(), 2);
  EXPECT_EQ(book.used(), 2);
  book.untake();
  EXPECT_EQ(book.used(), 1);
}

TEST(JobBook, ADiscardedJobIsCountedButNeverKept) {
  const SyntheticSimulator sim(8);
  ThreadPoolDispatcher pool(sim, 2);
  JobBook book(pool);
  const std::int64_t unwanted = book.submit(removal_of(0));
  book.discard(unwanted);  // before it arrives
  const std::int64_t wanted = book.submit(removal_of(1));
  std::vector<std::int64_t> seen;
  receive_until(book, wanted, seen);
  for (int i = 0; i < 1000 && book.in_flight() > 0; ++i) book.receive(1.0, nullptr);
  EXPECT_FALSE(book.arrived(unwanted));
  EXPECT_EQ(book.run(), 2);
  const std::int64_t late = book.submit(removal_of(2));
  receive_until(book, late, seen);
  book.discard(late);  // after it arrived
  EXPECT_FALSE(book.arrived(late));
}

TEST(JobBook, DrainingWaitsForWhatIsOutAndCountsIt) {
  const SyntheticSimulator sim(9, 0.1, 0.2);  // each job takes 0.2 s: both threads busy while it drains
  ThreadPoolDispatcher pool(sim, 2);
  JobBook book(pool);
  for (int i = 0; i < 4; ++i) book.submit(removal_of(i % 4));
  book.drain(false);  // queued ones dropped, running ones waited for
  EXPECT_EQ(book.in_flight(), 0);
  EXPECT_LE(book.run(), 2);                // two threads: only what they had started ran, the queued ones did not
  EXPECT_FALSE(book.receive(0, nullptr));  // nothing left to come
  EXPECT_EQ(book.used(), 0);
}

}  // namespace
}  // namespace sda
