#pragma once
// The signals that stop a growth, which while a StopSignals lives only set a
// flag, read by the growth at its next settle check or stage
// (cli/growth_run.hpp) to stop there with its checkpoint and collision in
// progress kept (exit status 3):
// - SIGTERM and SIGINT (a batch system's time limit, `kill`, Ctrl-C). A
//   second one ends the process at once, unless it is the same signal from
//   the same process within 0.5 s of the first: a launcher killed outright
//   sends its parent-death signal (prctl PR_SET_PDEATHSIG) once for each of
//   its threads, as the run is handed from one dying thread to the next, and
//   those are one request. (A sender the kernel does not name, as for a
//   terminal's Ctrl-C or raise(), is never taken for the same one.)
// - SIGHUP (the terminal or ssh session of the run has gone), likewise; but
//   if it was ignored when the StopSignals was made (`nohup`), it stays so.
// - SIGPIPE (the reader of the run's stderr has gone: `| tee log` ended, or
//   the script that started it was killed). Every later write to that pipe
//   would raise it again, so it does not end the process at a second one:
//   its handler stays, and once one came SIGPIPE is left ignored when the
//   StopSignals goes, so that the stop message (which then fails to write,
//   EPIPE) does not end the process before its exit status 3. Ignored when
//   the StopSignals was made, it stays ignored: writes fail, the run goes on.
// A stop signal blocked when the StopSignals was made (a launcher's thread
// that had them blocked started the run: the mask is inherited) is unblocked
// while it lives, so that one sent then or pending already stops the run.
// The previous handlers and signal mask come back when it goes.
// StopSignals nest: one made while another lives (a growth of `dustagg
// library`, which holds its own between aggregates) does nothing, and the
// signal received under the outer one stays received.
#include <csignal>

namespace dustagg::cli {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The signal received since the outermost living one was made (0: none;
  // the first if several).
  static int received();

 private:
  bool outer_;  // the outermost: it alone handles the signals
  struct sigaction old_term_{}, old_int_{}, old_hup_{}, old_pipe_{};
  sigset_t old_mask_{};
};

// The signal's name ("SIGTERM", "SIGINT", "SIGHUP", "SIGPIPE", or "a signal").
const char* signal_name(int sig);

}  // namespace dustagg::cli
