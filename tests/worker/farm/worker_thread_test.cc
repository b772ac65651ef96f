// Tests worker/farm/worker_thread.h with a real FarmWorker on ZeroMQ inproc: the thread works
// until stopped, whether or not a coordinator ever answers, and a bad endpoint fails at once.
#include "worker/farm/worker_thread.h"

#include <gtest/gtest.h>

#include <chrono>

#include "worker/synthetic/synthetic_simulator.h"

namespace sda {
namespace {

FarmWorkerSettings settings(const std::string& endpoint) {
  FarmWorkerSettings s;
  s.coordinator = endpoint;
  s.request_interval = 0.05;
  return s;
}

TEST(WorkerThread, StopsAndJoinsWithNoCoordinatorEverThere) {
  ZmqContext context;
  WorkerThread thread(context, settings("inproc://nobody-binds-here"),
                      [](const Scene&) { return std::make_unique<SyntheticSimulator>(1); });
  std::this_thread::sleep_for(std::chrono::milliseconds(120));  // a few unanswered requests
  EXPECT_FALSE(thread.failed());
  const auto start = std::chrono::steady_clock::now();
  const FarmWorkerCounters counters = thread.stop();
  // The loop checks its stop flag every 50 ms.
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  EXPECT_EQ(counters.jobs, 0);
  EXPECT_EQ(counters.outcomes, 0);
  EXPECT_EQ(thread.stop().jobs, 0) << "a second stop returns the same counters";
}

TEST(WorkerThread, AnEndpointZeroMqCannotConnectToThrowsWhenMade) {
  ZmqContext context;
  EXPECT_ANY_THROW(
      WorkerThread(context, settings("x"), [](const Scene&) { return std::make_unique<SyntheticSimulator>(1); }));
}

}  // namespace
}  // namespace sda
