#pragma once
// The wall-time limits of `dustagg grow` and `dustagg library`, for batch jobs
// with a time limit: --stop-after SECONDS stops after the first collision that
// ends past SECONDS of the command's wall time; --stop-before SECONDS stops
// before a collision that, run to the cap, would end past SECONDS. Either way
// the checkpoint is kept (growth_run.hpp, GrowthStopped; exit status 3).
// --stop-at SECONDS stops at SECONDS, inside a collision, and keeps that
// collision's state too, as SIGTERM and SIGINT do (cli/stop_signal.hpp).
// --collision-save-every SECONDS writes that state every SECONDS inside a
// long collision without stopping (for a kill that gives no warning).
// Beside them --progress-every SECONDS, how often a long collision says how
// far it is (growth/collision_progress.hpp).
#include <cstdlib>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace dustagg::cli {

namespace detail {
inline CLI::Validator seconds_validator() {
  return CLI::Validator(
      [](std::string& v) {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        return end != v.c_str() && *end == '\0' && x >= 0.0 ? std::string() : "must be seconds >= 0, not \"" + v + "\"";
      },
      "");
}
}  // namespace detail

inline void add_stop_options(CLI::App* sub, std::optional<double>& after, std::optional<double>& before,
                             std::optional<double>& at) {
  sub->add_option("--stop-after", after,
                  "stop after the first collision that ends with SECONDS of wall time used, keeping the "
                  "checkpoint (exit status 3; run again to continue: grow with --resume): for batch jobs with a time limit")
      ->type_name("SECONDS")
      ->check(detail::seconds_validator());
  sub->add_option("--stop-before", before,
                  "stop, keeping the checkpoint (exit status 3), before a collision that, if it ran to the cap "
                  "(collision.max_time) at its own time step and this run's pace, would end past SECONDS of wall "
                  "time: a batch job's limit less a margin (the first collision of a run always runs)")
      ->type_name("SECONDS")
      ->check(detail::seconds_validator());
  sub->add_option("--stop-at", at,
                  "stop at SECONDS of wall time, inside a collision if need be, keeping the checkpoint and the "
                  "collision in progress (OUT.partial.collision; exit status 3): --resume goes on from that step, "
                  "and the result is the same as without stopping. SIGTERM, SIGINT, SIGHUP (unless under nohup) "
                  "and a broken stderr pipe stop the same way at once")
      ->type_name("SECONDS")
      ->check(detail::seconds_validator());
}

inline void add_save_option(CLI::App* sub, double& every) {
  sub->add_option("--collision-save-every", every,
                  "inside a long collision, write the collision in progress (OUT.partial.collision, as --stop-at "
                  "keeps it) every SECONDS of wall time and go on, so that a run killed outright (SIGKILL, a crash) "
                  "loses at most that much: --resume goes on from there; 0: only when stopped")
      ->type_name("SECONDS")
      ->check(detail::seconds_validator())
      ->capture_default_str();
}

inline void add_progress_option(CLI::App* sub, double& every) {
  sub->add_option("--progress-every", every,
                  "a progress line every SECONDS of wall time inside a long collision (simulated time against the "
                  "cap, steps, contacts, internal energy, wall time to the cap); 0: none")
      ->type_name("SECONDS")
      ->check(detail::seconds_validator())
      ->capture_default_str();
}

}  // namespace dustagg::cli
