#pragma once
// Running one growth for the CLI: progress lines on stderr, a checkpoint after
// every stage (PATH.partial + .json, atomic; with every stage kept also
// PATH.partial.stages, in the library format; the one before it kept as
// PATH.partial.prev + .json, for a crash that tears it), resume from it, continue a
// smaller growth of the same configuration (--extend), and the final
// aggregate with its metadata. Shared by `dustagg grow` and `dustagg library`.
// (Reading what a run starts from: growth_sources.hpp.)
//
// A growth stopped inside a collision (--stop-at, a signal: cli/stop_signal.hpp) also keeps
// the collision in progress, PATH.partial.collision + .json
// (io/collision_snapshot_file.hpp), and --resume goes on with it from the
// step where it stopped: the result is bit for bit that of the run that
// never stopped. The pair names the checkpoint it belongs to (a fingerprint
// of its state) and the configuration; one that does not match is left
// alone, and the collision runs again from its start (the same result, later).
// Inside a long collision the pair is also written every
// --collision-save-every seconds (600 by default) without stopping, so that
// a run killed outright (SIGKILL, a crash) goes on from there too (a save
// replaces the pair in steps that each leave one whole, the new state first
// written beside the old as PATH.partial.collision.next).
#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "growth/grow.hpp"
#include "io/output_lock.hpp"
#include "io/read_growth_config.hpp"

namespace dustagg::cli {

struct GrowthRunOptions {
  std::string label;                     // prefix of progress lines
  bool quiet = false;
  // Seconds of wall time between the progress lines inside a collision
  // (growth/collision_progress.hpp); 0: none.
  double progress_every = 60.0;
  bool resume = false;
  // A grown aggregate (or a checkpoint) of this growth to a smaller N, to
  // continue from: its configuration must be this one apart from growth.N,
  // growth.C and output.path. Every draw is keyed by (seed, collision), so the
  // result equals the growth to this N from scratch. An own checkpoint
  // (--resume) takes precedence.
  std::string extend;
  // A wall-time limit: `seconds` counted from `since` (the command's start).
  struct TimeLimit {
    double seconds = 0.0;
    std::chrono::steady_clock::time_point since;
    // The option's value counted from now (nothing if it was not given).
    static std::optional<TimeLimit> from_now(std::optional<double> seconds) {
      if (!seconds) return std::nullopt;
      return TimeLimit{*seconds, std::chrono::steady_clock::now()};
    }
    // Seconds of wall time used since `since`.
    double used() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count(); }
  };
  // --stop-after: stop, checkpoint kept, after the first collision that ends
  // with at least the limit's seconds used.
  std::optional<TimeLimit> stop_after;
  // --stop-before: stop, checkpoint kept, at the first check of a collision
  // that, run to collision.max_time at its own time step and this run's pace
  // (seconds_per_particle_step), would end past the limit; the collision is
  // dropped (the checkpoint is before it).
  std::optional<TimeLimit> stop_before;
  // --stop-at: stop, checkpoint and collision in progress kept, at the first
  // settle check (or stage) with at least the limit's seconds used.
  std::optional<TimeLimit> stop_at;
  // --collision-save-every: seconds of wall time between the saves of the
  // collision in progress (as a stop keeps it) inside a long collision, so
  // that a kill or crash loses at most that much of it; 0: saved only when stopped.
  double collision_save_every = 600.0;
  nlohmann::ordered_json config;         // the full resolved configuration (metadata)
};

struct GrowthRunResult {
  GrowthState state;
  LibraryAggregate stages;  // every stage, when asked for
  double wall_seconds = 0.0;
  bool finished_before = false;  // --resume found the growth finished: nothing was grown or written
  // the lock on g.output (io/output_lock.hpp), held until the result goes:
  // the caller keeps it until its remove_checkpoint
  std::shared_ptr<const io::OutputLock> lock;
};

// Thrown when a run stops at --stop-after, --stop-before, --stop-at or a
// signal (cli/stop_signal.hpp): its checkpoint (and collision in progress) is
// on disk and --resume continues it (main exits with status 3).
struct GrowthStopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Another process is growing the output (its lock is held): a ConfigError on
// output.path; lock() says which file and holder.
struct OutputInUse : ConfigError {
  OutputInUse(const std::string& output, const std::string& lock)
      : ConfigError("output.path", "\"" + output + "\"",
                    "another process is growing it (" + lock + "): wait for it to end, or choose another output.path"),
        lock_(lock) {}
  const std::string& lock() const { return lock_; }

 private:
  std::string lock_;
};

// Grows plan into g.output (checkpointing on the way) and writes it with
// metadata. The checkpoint stays until the caller, its own outputs written
// too, calls remove_checkpoint: a crash before then resumes from it. Another
// process growing g.output (its lock held) is an OutputInUse, before anything
// is read or written. Without
// opt.resume an existing checkpoint is an error (it is never overwritten);
// with it, a finished growth of the same configuration at g.output is
// returned as it is (finished_before), also beside the checkpoint of its last
// stage but one that a run killed before its remove_checkpoint left
// (finished_after, growth_sources.hpp): the caller removes that checkpoint.
GrowthRunResult run_growth(const io::GrowthConfig& g, const GrowthRunOptions& opt, bool keep_stages);

// Makes sure the growth can write `output` (output.path) before it starts
// (run_growth calls it once the rest of the configuration is read),
// so that no run of days fails at its first write or its last: a
// ConfigError if it names a directory, or its directory is not one or
// cannot be made; a directory that is missing (`--out cas_M15/seed_3.txt`)
// is made, with its parents.
void prepare_output_path(const std::string& output);

// Removes the checkpoint of the growth into `output` (OUT.partial, its .json
// and .stages, the previous one, OUT.partial.prev and its .json, and the
// collision in progress, OUT.partial.collision, its .json and .next).
void remove_checkpoint(const std::string& output);

}  // namespace dustagg::cli
