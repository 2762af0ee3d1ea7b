#pragma once
// Where a growth run (growth_run.hpp) starts from: its own checkpoint
// (--resume; the one before it where a crash tore it), the collision in
// progress beside it, a smaller grown aggregate of the same configuration
// (--extend), or the finished growth itself (nothing left to do). Each is
// checked against the run's configuration; errors name the option and the file.
#include <optional>
#include <string>

#include "cli/growth_run.hpp"
#include "growth/collision.hpp"
#include "growth/fragment_library.hpp"
#include "growth/grow.hpp"
#include "io/read_growth_config.hpp"
#include "state/sphere_store.hpp"

namespace dustagg::cli {

// What the checkpoint file keeps of a state (its columns), as a fingerprint:
// a collision in progress names the checkpoint it starts from by it.
std::string checkpoint_fingerprint(const SphereStore& s);

// A stopped run's collision in progress, with the wall and CPU time [s] of the runs before.
struct InProgress {
  CollisionSnapshot snapshot;
  double wall = 0.0;
  std::optional<double> cpu;
};

// The collision in progress at `path` beside the checkpoint cp (whose
// checkpoint_fingerprint is cp_print), if it is the one that comes after it,
// of this configuration; otherwise nothing (said on stderr when there was a
// pair that does not fit: that collision runs again from its start).
std::optional<InProgress> load_in_progress(const std::string& path, const GrowthRunOptions& opt,
                                           const GrowthState& cp, const std::string& cp_print);

struct Checkpoint {
  GrowthState state;
  double wall = 0.0;  // wall time of the runs that made it [s]
  std::optional<double> cpu;  // their CPU time [s]; unknown for checkpoints of builds that did not record it
  std::string path;  // the file it was read from
};

// The checkpoint OUT.partial, or the one before it where a crash tore it
// (io::write_checkpoint); nothing if there is none.
std::optional<Checkpoint> load_checkpoint(const std::string& partial, const GrowthRunOptions& opt, double density);

// With --resume and no checkpoint: the finished growth of this configuration
// at the output path, if there is one (a re-submitted batch task that already
// finished must not grow it again). Its stages, when kept, come from
// OUT.stages.txt; without that file it is grown again.
std::optional<GrowthRunResult> load_finished(const io::GrowthConfig& g, const GrowthRunOptions& opt,
                                             bool keep_stages);

// With --resume and the checkpoint cp of the stage before the last one: the
// finished growth at the output path that the run which made cp wrote, when
// that run was killed after writing it and before removing cp (a library
// measures the stages in between, for seconds). It must be of this
// configuration and go on from cp (the same collision records up to cp's
// stage); otherwise nothing, and the growth goes on from cp as before. Its
// stages, when kept, come from OUT.stages.txt, or else are cp's
// (stages_path) and its own last state.
std::optional<GrowthRunResult> finished_after(const Checkpoint& cp, const std::string& stages_path,
                                              const io::GrowthConfig& g, const GrowthRunOptions& opt,
                                              bool keep_stages);

// The growth to continue with --extend: it must exist and be smaller than the plan.
Checkpoint load_extension(const std::string& path, const GrowthRunOptions& opt, const GrowthPlan& plan,
                          double density);

// The stages of a checkpointed run that keeps every stage: one per projectile
// used, the last one the state (they are written first, so a crash may leave
// them one ahead, never behind). An extension cannot keep them (an error).
LibraryAggregate checkpointed_stages(const std::string& from, const std::string& stages_path, const GrowthState& st,
                                     bool extension);

}  // namespace dustagg::cli
