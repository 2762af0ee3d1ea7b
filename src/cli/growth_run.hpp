#pragma once
// Running one growth for the CLI: progress lines on stderr, a checkpoint after
// every stage (PATH.partial + .json, atomic; with every stage kept also
// PATH.partial.stages, in the library format), resume from it, continue a
// smaller growth of the same configuration (--extend), and the final
// aggregate with its metadata. Shared by `dustagg grow` and `dustagg library`.
#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "growth/grow.hpp"
#include "io/read_growth_config.hpp"

namespace dustagg::cli {

struct GrowthRunOptions {
  std::string label;                     // prefix of progress lines
  bool quiet = false;
  bool resume = false;
  // A grown aggregate (or a checkpoint) of this growth to a smaller N, to
  // continue from: its configuration must be this one apart from growth.N,
  // growth.C and output.path. Every draw is keyed by (seed, collision), so the
  // result equals the growth to this N from scratch. An own checkpoint
  // (--resume) takes precedence.
  std::string extend;
  // --stop-after: stop, checkpoint kept, after the first collision that ends
  // with at least `seconds` of wall time used since `since` (the command's start).
  struct StopAfter {
    double seconds = 0.0;
    std::chrono::steady_clock::time_point since;
    // The option's value counted from now (nothing if it was not given).
    static std::optional<StopAfter> from_now(std::optional<double> seconds) {
      if (!seconds) return std::nullopt;
      return StopAfter{*seconds, std::chrono::steady_clock::now()};
    }
  };
  std::optional<StopAfter> stop_after;
  nlohmann::ordered_json config;         // the full resolved configuration (metadata)
};

struct GrowthRunResult {
  GrowthState state;
  LibraryAggregate stages;  // every stage, when asked for
  double wall_seconds = 0.0;
};

// Thrown when a run stops at --stop-after: its checkpoint is on disk and
// --resume continues it (main exits with status 3).
struct GrowthStopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Grows plan into g.output (checkpointing on the way) and writes it with metadata.
GrowthRunResult run_growth(const io::GrowthConfig& g, const GrowthRunOptions& opt, bool keep_stages);

}  // namespace dustagg::cli
