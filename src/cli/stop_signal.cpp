#include "cli/stop_signal.hpp"

#include <pthread.h>

#include <initializer_list>

namespace dustagg::cli {
namespace {

volatile std::sig_atomic_t received_signal = 0;  // the first of them
volatile std::sig_atomic_t pipe_broken = 0;  // a SIGPIPE came (first or not)
int living = 0;  // StopSignals alive (main thread only)

extern "C" void on_stop_signal(int sig) {
  if (received_signal == 0) received_signal = sig;
  if (sig == SIGPIPE) pipe_broken = 1;
}

// Handle sig with on_stop_signal, keeping its disposition in old; one that was
// ignored stays ignored if keep_ignored.
void handle(int sig, int flags, bool keep_ignored, struct sigaction& old) {
  sigaction(sig, nullptr, &old);
  if (keep_ignored && old.sa_handler == SIG_IGN) return;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = flags;
  sigaction(sig, &sa, nullptr);
}

}  // namespace

StopSignals::StopSignals() : outer_(living++ == 0) {
  if (!outer_) return;
  received_signal = 0;
  pipe_broken = 0;
  // SA_RESETHAND: a second signal takes the default action, the process ends
  handle(SIGTERM, SA_RESETHAND, false, old_term_);
  handle(SIGINT, SA_RESETHAND, false, old_int_);
  handle(SIGHUP, SA_RESETHAND, true, old_hup_);
  handle(SIGPIPE, 0, true, old_pipe_);
  // last: one pending already comes now, to the handler
  sigset_t stop;
  sigemptyset(&stop);
  for (const int sig : {SIGTERM, SIGINT, SIGHUP, SIGPIPE}) sigaddset(&stop, sig);
  pthread_sigmask(SIG_UNBLOCK, &stop, &old_mask_);
}

StopSignals::~StopSignals() {
  --living;
  if (!outer_) return;
  // first: one blocked before stays pending, not taking the old action here
  pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGHUP, &old_hup_, nullptr);
  if (pipe_broken) {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    sigaction(SIGPIPE, &ignore, nullptr);
  } else {
    sigaction(SIGPIPE, &old_pipe_, nullptr);
  }
}

int StopSignals::received() { return received_signal; }

const char* signal_name(int sig) {
  if (sig == SIGTERM) return "SIGTERM";
  if (sig == SIGINT) return "SIGINT";
  if (sig == SIGHUP) return "SIGHUP";
  if (sig == SIGPIPE) return "SIGPIPE";
  return "a signal";
}

}  // namespace dustagg::cli
