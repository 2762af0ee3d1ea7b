// cli/stop_signal.hpp: while a StopSignals lives the stop signals only set
// the flag a growth reads at its next check; StopSignals nest (the library's
// holds between its growths, each growth has its own); one blocked at the
// start is unblocked, so that one pending already is received; the previous
// handlers and mask come back. A second coming of one ends the process, unless
// it is the same signal from the same process at once (a dying launcher's
// parent-death signal, once per thread); those run in a child process.
// raise() delivers an unblocked signal before
// it returns, so each step here is deterministic; a handler wrongly left to
// the default action would end this test program (a failure too).
#include <gtest/gtest.h>

#include <pthread.h>
#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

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

// Runs steps in a child process under a StopSignals; how the child ended:
// 3 if it lived on with SIGTERM or SIGINT received, 128 + the signal that
// ended it, or another exit status.
template <class Steps>
int in_child(Steps steps) {
  const pid_t pid = fork();
  if (pid == 0) {
    const StopSignals s;
    steps();
    _exit(StopSignals::received() == SIGTERM || StopSignals::received() == SIGINT ? 3 : 4);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status);
}

void sleep_seconds(double s) {
  struct timespec t {};
  t.tv_sec = static_cast<time_t>(s);
  t.tv_nsec = static_cast<long>((s - static_cast<double>(t.tv_sec)) * 1e9);
  while (nanosleep(&t, &t) != 0) {
  }
}

// A launcher killed outright (SIGKILL) sends its run the parent-death
// signal once for each of its threads, in microseconds, all from its pid:
// the run takes them as the one request they are, and stops as at one.
TEST(StopSignals, TheSameSignalFromTheSameProcessAtOnceIsOneRequest) {
  EXPECT_EQ(in_child([] {
              for (int i = 0; i < 3; ++i) kill(getpid(), SIGTERM);  // delivered before kill returns
            }),
            3);
}

// A second one from another process (`kill` again, a batch system's second
// SIGTERM) ends the process at once, as the default action would.
TEST(StopSignals, ASecondOneFromAnotherProcessEndsTheProcess) {
  EXPECT_EQ(in_child([] {
              kill(getpid(), SIGTERM);
              const pid_t other = fork();
              if (other == 0) {
                kill(getppid(), SIGTERM);
                _exit(0);
              }
              waitpid(other, nullptr, 0);
              sleep_seconds(5.0);  // the signal ends it before
            }),
            128 + SIGTERM);
}

// The same process again after the repeat window (0.5 s) is a second one;
// and one whose sender is not known (raise(), a terminal's Ctrl-C) always is.
TEST(StopSignals, TheSameProcessAgainLaterOrAnUnknownSenderEndsTheProcess) {
  EXPECT_EQ(in_child([] {
              kill(getpid(), SIGTERM);
              sleep_seconds(0.6);
              kill(getpid(), SIGTERM);
            }),
            128 + SIGTERM);
  EXPECT_EQ(in_child([] {
              raise(SIGINT);
              raise(SIGINT);
            }),
            128 + SIGINT);
}

}  // namespace
}  // namespace dustagg
