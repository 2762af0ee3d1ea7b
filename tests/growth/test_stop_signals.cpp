// cli/stop_signal.hpp: while a StopSignals lives the stop signals only set
// the flag a growth reads at its next check; StopSignals nest (the library's
// holds between its growths, each growth has its own); one blocked at the
// start is unblocked, so that one pending already is received; the previous
// handlers and mask come back. raise() delivers an unblocked signal before
// it returns, so each step here is deterministic; a handler wrongly left to
// the default action would end this test program (a failure too).
#include <gtest/gtest.h>

#include <pthread.h>
#include <signal.h>

#include "cli/stop_signal.hpp"

namespace dustagg {
namespace {

using cli::StopSignals;

extern "C" void known_handler(int) {}

// SIGTERM's handler is known_handler for the test, the old one after.
struct KnownTermHandler {
  struct sigaction old {};
  KnownTermHandler() {
    struct sigaction sa {};
    sa.sa_handler = known_handler;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGTERM, &sa, &old);
  }
  ~KnownTermHandler() { sigaction(SIGTERM, &old, nullptr); }
};

bool term_handler_is_known() {
  struct sigaction now {};
  sigaction(SIGTERM, nullptr, &now);
  return now.sa_handler == known_handler;
}

TEST(StopSignals, ANestedOneNeitherForgetsTheSignalNorTakesTheHandlersAway) {
  const KnownTermHandler known;
  {
    const StopSignals outer;
    EXPECT_EQ(StopSignals::received(), 0);
    EXPECT_FALSE(term_handler_is_known());
    { const StopSignals inner; }  // a growth of the library, gone
    EXPECT_FALSE(term_handler_is_known()) << "a nested one gave the old handler back";
    raise(SIGTERM);  // between two growths of a library
    EXPECT_EQ(StopSignals::received(), SIGTERM);
    {
      const StopSignals inner;  // the next growth's
      EXPECT_EQ(StopSignals::received(), SIGTERM) << "the nested one forgot the signal";
      raise(SIGINT);
    }
    EXPECT_EQ(StopSignals::received(), SIGTERM) << "the first signal names the stop";
  }
  EXPECT_TRUE(term_handler_is_known()) << "the old SIGTERM handler did not come back";
  const StopSignals next;
  EXPECT_EQ(StopSignals::received(), 0) << "a new outermost one starts afresh";
}

TEST(StopSignals, OneBlockedAndPendingAtTheStartIsReceivedAndTheMaskComesBack) {
  const KnownTermHandler known;
  sigset_t term, old;
  sigemptyset(&term);
  sigaddset(&term, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &term, &old);
  raise(SIGTERM);  // pending
  {
    const StopSignals s;
    EXPECT_EQ(StopSignals::received(), SIGTERM) << "the pending signal was not taken";
    sigset_t now;
    pthread_sigmask(SIG_SETMASK, nullptr, &now);
    EXPECT_FALSE(sigismember(&now, SIGTERM)) << "blocked while the StopSignals lives";
  }
  sigset_t after;
  pthread_sigmask(SIG_SETMASK, nullptr, &after);
  EXPECT_TRUE(sigismember(&after, SIGTERM)) << "the old mask did not come back";
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
}

}  // namespace
}  // namespace dustagg
