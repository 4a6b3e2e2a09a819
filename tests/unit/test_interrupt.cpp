// core/interrupt.h: a signal inside the scope only raises the flag; a second one ends the process;
// the scope restores the handlers it found and leaves no request behind.
#include "core/interrupt.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>

namespace {

volatile std::sig_atomic_t g_own_handler_calls = 0;
extern "C" void ownHandler(int) { g_own_handler_calls = g_own_handler_calls + 1; }

}  // namespace

TEST(Interrupt, NoRequestOutsideAScopeOrBeforeASignal) {
  EXPECT_FALSE(twin::interruptRequested());
  EXPECT_EQ(twin::interruptSignal(), 0);
  const twin::InterruptScope scope;
  EXPECT_FALSE(twin::interruptRequested());
}

TEST(Interrupt, SigintAndSigtermRaiseTheFlagAndTheProcessGoesOn) {
  for (const int sig : {SIGINT, SIGTERM}) {
    {
      const twin::InterruptScope scope;
      ASSERT_EQ(std::raise(sig), 0);
      EXPECT_TRUE(twin::interruptRequested()) << sig;
      EXPECT_EQ(twin::interruptSignal(), sig);
    }
    // Ended with the scope: the next command starts without a request.
    EXPECT_FALSE(twin::interruptRequested());
    const twin::InterruptScope next;
    EXPECT_FALSE(twin::interruptRequested()) << sig;
  }
}

TEST(Interrupt, ScopeRestoresTheHandlerItFound) {
  std::signal(SIGINT, ownHandler);
  { const twin::InterruptScope scope; }
  g_own_handler_calls = 0;
  ASSERT_EQ(std::raise(SIGINT), 0);
  EXPECT_EQ(g_own_handler_calls, 1);
  std::signal(SIGINT, SIG_DFL);
}

// A script's background job starts with SIGINT ignored (so the terminal's Ctrl-C leaves it
// running): it stays ignored in the scope and after it.
TEST(Interrupt, AnIgnoredSignalStaysIgnored) {
  std::signal(SIGINT, SIG_IGN);
  {
    const twin::InterruptScope scope;
    ASSERT_EQ(std::raise(SIGINT), 0);
    EXPECT_FALSE(twin::interruptRequested());
    ASSERT_EQ(std::raise(SIGTERM), 0);  // not ignored: handled
    EXPECT_TRUE(twin::interruptRequested());
  }
  struct sigaction now {};
  sigaction(SIGINT, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_IGN);
  std::signal(SIGINT, SIG_DFL);
}

TEST(InterruptDeathTest, SecondSignalEndsTheProcessAtOnce) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        const twin::InterruptScope scope;
        std::raise(SIGINT);
        std::raise(SIGINT);
        std::exit(0);  // not reached: the second one has the default action
      },
      ::testing::KilledBySignal(SIGINT), "");
}
