// The sensor rig's worker thread: jobs run in submission order, wait() returns only after its job
// (and every earlier one) has run, a job's exception reaches the waiter, and the destructor runs
// what is still queued.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "sensors/ordered_worker.h"

using namespace twin;

TEST(OrderedWorker, RunsJobsInOrderAndWaitMeansDone) {
  OrderedWorker w;
  // Job k records the place it ran in. The counter is the worker's alone; the main thread reads
  // only the places of jobs it has waited for (written before their wait returned), while later
  // jobs may still be writing theirs: no element is shared without the wait between.
  int ran = 0;
  std::array<int, 50> place;
  place.fill(-1);
  std::vector<OrderedWorker::Ticket> tickets;
  for (int k = 0; k < 50; ++k)
    tickets.push_back(w.submit([&ran, &place, k] {
      if (k % 10 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      place[k] = ran++;
    }));
  w.wait(tickets[24]);
  for (int k = 0; k < 25; ++k) EXPECT_EQ(place[k], k);
  w.wait(tickets.back());
  for (int k = 0; k < 50; ++k) EXPECT_EQ(place[k], k);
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
