#pragma once
// The wall-time limits of `dustagg grow` and `dustagg library`, for batch jobs
// with a time limit: --stop-after SECONDS stops after the first collision that
// ends past SECONDS of the command's wall time; --stop-before SECONDS stops
// before a collision that, run to the cap, would end past SECONDS. Either way
// the checkpoint is kept (growth_run.hpp, GrowthStopped; exit status 3).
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

inline void add_stop_options(CLI::App* sub, std::optional<double>& after, std::optional<double>& before) {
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
}

}  // namespace dustagg::cli
