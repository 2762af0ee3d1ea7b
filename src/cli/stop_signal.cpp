#include "cli/stop_signal.hpp"

#include <pthread.h>
#include <time.h>
#include <unistd.h>

#include <initializer_list>

namespace dustagg::cli {
namespace {

volatile std::sig_atomic_t received_signal = 0;  // the first of them
volatile std::sig_atomic_t pipe_broken = 0;  // a SIGPIPE came (first or not)
int living = 0;  // StopSignals alive (main thread only)

// Of SIGTERM, SIGINT and SIGHUP each, its first coming: whether it came, from
// which process (0: the kernel, a terminal's Ctrl-C), and when. Only that
// signal's handler reads or writes its slot (it is blocked while its handler
// runs), and the constructor before the handlers are set.
struct FirstComing {
  bool came = false;
  pid_t sender = 0;
  struct timespec at {};
};
FirstComing first_term, first_int, first_hup;

FirstComing* first_of(int sig) {
  if (sig == SIGTERM) return &first_term;
  if (sig == SIGINT) return &first_int;
  if (sig == SIGHUP) return &first_hup;
  return nullptr;
}

// How soon after the first the same signal from the same process counts as
// the same request, not a second one: a launcher killed outright (SIGKILL)
// sends its parent-death signal once for each of its threads, as the run is
// handed from one dying thread to the next, within microseconds.
constexpr long repeat_window_ns = 500'000'000;

extern "C" void on_stop_signal(int sig, siginfo_t* info, void*) {
  if (sig == SIGPIPE) pipe_broken = 1;
  const pid_t sender = info != nullptr && info->si_code == SI_USER ? info->si_pid : 0;
  struct timespec now {};
  clock_gettime(CLOCK_MONOTONIC, &now);
  FirstComing* first = first_of(sig);
  if (first == nullptr || !first->came) {  // SIGPIPE, or the first coming of this one
    if (received_signal == 0) received_signal = sig;
    if (first != nullptr) *first = FirstComing{true, sender, now};
    return;
  }
  const long long since = (static_cast<long long>(now.tv_sec) - first->at.tv_sec) * 1'000'000'000LL +
                          (now.tv_nsec - first->at.tv_nsec);
  if (sender != 0 && sender == first->sender && since < repeat_window_ns) return;
  // a second one: the process ends now, as at the signal's default action
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  sigaction(sig, &dfl, nullptr);
  raise(sig);  // blocked while this handler runs: it ends the process as the handler returns
}

// Handle sig with on_stop_signal, keeping its disposition in old; one that was
// ignored stays ignored if keep_ignored.
void handle(int sig, bool keep_ignored, struct sigaction& old) {
  sigaction(sig, nullptr, &old);
  if (keep_ignored && old.sa_handler == SIG_IGN) return;
  struct sigaction sa {};
  sa.sa_sigaction = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_SIGINFO;
  sigaction(sig, &sa, nullptr);
}

}  // namespace

StopSignals::StopSignals() : outer_(living++ == 0) {
  if (!outer_) return;
  received_signal = 0;
  pipe_broken = 0;
  first_term = first_int = first_hup = FirstComing{};
  // a second SIGTERM, SIGINT or SIGHUP ends the process (on_stop_signal)
  handle(SIGTERM, false, old_term_);
  handle(SIGINT, false, old_int_);
  handle(SIGHUP, true, old_hup_);
  handle(SIGPIPE, true, old_pipe_);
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
