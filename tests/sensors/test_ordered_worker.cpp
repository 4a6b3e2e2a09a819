// The sensor rig's worker thread: jobs run in submission order, wait() returns only after its job
// (and every earlier one) has run, a job's exception reaches the waiter, and the destructor runs
// what is still queued.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "sensors/ordered_worker.h"

using namespace twin;

TEST(OrderedWorker, RunsJobsInOrderAndWaitMeansDone) {
  OrderedWorker w;
  std::vector<int> order;  // written only by the worker, read after wait()
  std::vector<OrderedWorker::Ticket> tickets;
  for (int k = 0; k < 50; ++k)
    tickets.push_back(w.submit([&order, k] {
      if (k % 10 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      order.push_back(k);
    }));
  w.wait(tickets[24]);
  ASSERT_GE(order.size(), 25u);
  for (int k = 0; k < 25; ++k) EXPECT_EQ(order[k], k);
  w.wait(tickets.back());
  ASSERT_EQ(order.size(), 50u);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(order[k], k);
}

TEST(OrderedWorker, AJobsErrorReachesTheWaiterAndTheWorkerGoesOn) {
  OrderedWorker w;
  const auto bad = w.submit([] { throw std::runtime_error("tactile frame 7 failed"); });
  try {
    w.wait(bad);
    FAIL() << "expected the job's exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "tactile frame 7 failed");
  }
  std::atomic<bool> ran{false};
  w.wait(w.submit([&] { ran = true; }));
  EXPECT_TRUE(ran);
}

TEST(OrderedWorker, DestructorRunsWhatIsQueued) {
  std::atomic<int> count{0};
  {
    OrderedWorker w;
    for (int k = 0; k < 20; ++k)
      w.submit([&] {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        ++count;
      });
  }
  EXPECT_EQ(count, 20);
}

TEST(OrderedWorker, AnErrorNobodyWaitedForIsReportedOnceByTheNextSubmit) {
  OrderedWorker w(2);  // bounded: submit() waits for a free slot
  const auto bad = w.submit([] { throw std::runtime_error("png write failed"); });
  // Let the failing job run without waiting for it, as a producer that only submits would.
  while (true) {
    try {
      w.submit([] {});
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "png write failed");
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_NO_THROW(w.wait(bad));  // reported once
  EXPECT_NO_THROW(w.waitAll());
}
