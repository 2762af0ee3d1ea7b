#include "cli/stop_signal.hpp"

namespace dustagg::cli {
namespace {

volatile std::sig_atomic_t received_signal = 0;

extern "C" void on_stop_signal(int sig) { received_signal = sig; }

}  // namespace

StopSignals::StopSignals() {
  received_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // a second signal takes the default action: the process ends
  sigaction(SIGTERM, &sa, &old_term_);
  sigaction(SIGINT, &sa, &old_int_);
}

StopSignals::~StopSignals() {
  sigaction(SIGTERM, &old_term_, nullptr);
  sigaction(SIGINT, &old_int_, nullptr);
}

int StopSignals::received() { return received_signal; }

const char* signal_name(int sig) {
  if (sig == SIGTERM) return "SIGTERM";
  if (sig == SIGINT) return "SIGINT";
  return "a signal";
}

}  // namespace dustagg::cli
