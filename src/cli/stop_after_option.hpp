#pragma once
// The --stop-after option of `dustagg grow` and `dustagg library`: stop after
// the first collision that ends past SECONDS of the command's wall time, the
// checkpoint kept (growth_run.hpp, GrowthStopped; exit status 3).
#include <cstdlib>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace dustagg::cli {

inline CLI::Option* add_stop_after_option(CLI::App* sub, std::optional<double>& seconds) {
  return sub
      ->add_option("--stop-after", seconds,
                   "stop after the first collision that ends with SECONDS of wall time used, keeping the "
                   "checkpoint (exit status 3; continue with --resume): for batch jobs with a time limit")
      ->type_name("SECONDS")
      ->check(CLI::Validator(
          [](std::string& v) {
            char* end = nullptr;
            const double x = std::strtod(v.c_str(), &end);
            return end != v.c_str() && *end == '\0' && x >= 0.0 ? std::string()
                                                                 : "must be seconds >= 0, not \"" + v + "\"";
          },
          ""));
}

}  // namespace dustagg::cli
