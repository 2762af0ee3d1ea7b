#pragma once
// SIGTERM and SIGINT (a batch system's time limit, Ctrl-C) during a growth:
// while a StopSignals lives, the first of them only sets a flag, which the
// growth reads at its next settle check or stage (cli/growth_run.hpp) to stop
// there with its checkpoint and collision in progress kept (exit status 3);
// the handler is reset by that first signal, so a second one ends the
// process at once. The previous handlers come back when it goes.
#include <csignal>

namespace dustagg::cli {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The signal received since construction (0: none).
  static int received();

 private:
  struct sigaction old_term_{}, old_int_{};
};

// The signal's name ("SIGTERM", "SIGINT", or its number).
const char* signal_name(int sig);

}  // namespace dustagg::cli
