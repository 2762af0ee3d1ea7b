#include "cli/growth_run.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "cli/growth_sources.hpp"
#include "cli/stop_signal.hpp"
#include "core/error.hpp"
#include "core/version.hpp"
#include "growth/collision_progress.hpp"
#include "growth/progress_estimate.hpp"
#include "io/aggregate_file.hpp"
#include "io/collision_snapshot_file.hpp"
#include "io/growth_records.hpp"
#include "io/library_file.hpp"

namespace dustagg::cli {
namespace {

// CPU time of this process since c0 [s] (growth is single-threaded: one core's time).
double cpu_seconds(std::clock_t c0) { return static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC; }

// CPU time of the whole run: that of the runs before a resume plus this one's.
std::optional<double> cpu_total(std::optional<double> before, std::clock_t c0) {
  if (!before) return std::nullopt;
  return *before + cpu_seconds(c0);
}

nlohmann::ordered_json metadata(const io::GrowthConfig& g, const GrowthRunOptions& opt, const GrowthState& st,
                                double wall, std::optional<double> cpu, bool complete) {
  nlohmann::ordered_json j;
  j["program"] = "dustagg";
  j["version"] = version;
  j["complete"] = complete;
  j["seed"] = g.plan.seed;
  j["N"] = g.plan.N;
  j["M"] = g.plan.M;
  j["C"] = g.plan.C;
  j["mode"] = to_string(g.plan.mode);
  j["weld"] = g.plan.weld;
  j["projectiles_used"] = st.projectiles_used;
  j["wall_time_s"] = wall;
  j["cpu_time_s"] = cpu ? nlohmann::ordered_json(*cpu) : nlohmann::ordered_json(nullptr);  // null: not known
  j["config"] = opt.config;
  auto recs = nlohmann::ordered_json::array();
  for (const auto& r : st.records) recs.push_back(io::to_json(r));
  j["collisions"] = recs;
  if (complete) j["metrics"] = io::metrics_json(st.aggregate, g.engine.density);
  return j;
}

}  // namespace

GrowthRunResult run_growth(const io::GrowthConfig& g, const GrowthRunOptions& opt, bool keep_stages) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const std::clock_t c0 = std::clock();
  const std::string partial = g.output + ".partial";
  const std::string stages_partial = partial + ".stages";  // every stage so far, when kept
  const std::string in_progress = partial + ".collision";  // the collision in progress of a stopped run
  GrowthRunResult res;
  const StopSignals signals;  // SIGTERM, SIGINT, SIGHUP, SIGPIPE: stop at the next check, keeping everything

  GrowthPlan plan = g.plan;
  const std::optional<FragmentLibrary> library = io::library_for(plan, g.library_dir, g.engine.density);
  if (library) plan.library = &*library;
  prepare_output_path(g.output);  // the last check of the configuration: it may make a directory
  try {
    res.lock = std::make_shared<const io::OutputLock>(g.output);
  } catch (const io::OutputBusy& busy) {
    throw OutputInUse(g.output, busy.what());
  } catch (const std::runtime_error& e) {  // its directory cannot be written in: nor could the growth be
    throw ConfigError("output.path", "\"" + g.output + "\"", e.what());
  }

  std::optional<GrowthState> resume;
  double wall_before = 0.0;  // of the runs that made the checkpoint: the sidecar has the totals
  std::optional<double> cpu_before = 0.0;  // unknown (and so the total) if the checkpoint did not record it
  std::optional<Checkpoint> cp;
  if (!opt.resume && std::filesystem::exists(partial))
    throw ConfigError("output.path", "\"" + g.output + "\" has the checkpoint " + partial +
                                         " of an unfinished run: continue it with --resume, or remove " + partial +
                                         " and its .json to start again");
  if (opt.resume) cp = load_checkpoint(partial, opt, g.engine.density);
  // --resume on a finished growth: nothing to do (beside its checkpoint, the
  // one its run had no time to remove, which the caller removes)
  std::optional<GrowthRunResult> done;
  if (cp) done = finished_after(*cp, stages_partial, g, opt, keep_stages);
  else if (opt.resume) done = load_finished(g, opt, keep_stages);
  if (done) {
    const std::string left_over =
        cp ? std::string("; its checkpoint ") + cp->path + ", which the run that finished it had no time to remove, goes"
           : std::string();
    if (!opt.quiet)
      std::fprintf(stderr, "%s %s is finished already (N = %zu): nothing to do (--resume)%s\n", opt.label.c_str(),
                   g.output.c_str(), done->state.aggregate.size(), left_over.c_str());
    done->lock = std::move(res.lock);
    return std::move(*done);
  }
  const bool extending = !cp && !opt.extend.empty();
  if (extending) cp = load_extension(opt.extend, opt, plan, g.engine.density);
  std::optional<InProgress> going_on;  // the collision in progress of the run that made the checkpoint
  std::string stage_print;  // checkpoint_fingerprint of the checkpoint on disk
  if (cp) {
    const std::string& from = cp->path;
    if (keep_stages) res.stages = checkpointed_stages(from, stages_partial, cp->state, extending);
    stage_print = checkpoint_fingerprint(cp->state.aggregate);
    if (!extending && plan.mode == GrowthMode::collisions && cp->state.projectiles_used < plan.C)
      going_on = load_in_progress(in_progress, opt, cp->state, stage_print);
    resume = std::move(cp->state);
    wall_before = going_on ? going_on->wall : cp->wall;
    cpu_before = going_on ? going_on->cpu : cp->cpu;
    if (!opt.quiet) {
      std::fprintf(stderr, "%s %s from %s after %u of %u projectiles (%.1f s of wall time before)\n",
                   opt.label.c_str(), extending ? "extending" : "resuming", from.c_str(),
                   resume->projectiles_used, plan.C, wall_before);
      if (going_on)
        std::fprintf(stderr, "%s going on with collision %u from step %llu of its attempt %u (%s)\n",
                     opt.label.c_str(), going_on->snapshot.index,
                     static_cast<unsigned long long>(going_on->snapshot.steps), going_on->snapshot.attempt + 1,
                     in_progress.c_str());
    }
  }

  // What this run does of the growth (the pace, the estimates): the
  // collisions after the checkpoint, less the steps of a collision gone on
  // with that the stopped run had done (all of its attempts so far)
  const RunPart this_run(resume ? resume->records.size() : 0,
                         going_on ? static_cast<double>(going_on->snapshot.record.steps + going_on->snapshot.steps)
                                  : 0.0);
  // the checkpoint on disk is whole, so the next one may keep it as the previous one
  bool checkpoint_whole = !cp || cp->path != io::previous_checkpoint(partial);
  if (extending) {
    // the own checkpoint from the start, as for a run from scratch: a stop in
    // the first collision keeps that collision beside it
    // (stage_print is already FILE's state's)
    io::write_checkpoint(partial, resume->aggregate, metadata(g, opt, *resume, wall_before, cpu_before, false), false);
  }
  const auto stop = [&](const std::string& why, std::uint32_t projectiles_used) {
    throw GrowthStopped("stopped (" + why + ") after " + std::to_string(projectiles_used) + " of " +
                        std::to_string(plan.C) + " projectiles; the checkpoint " + partial +
                        " is kept: the same command" + (opt.resume ? "" : " with --resume") + " continues it");
  };
  // --stop-before: each stage sets the pace and how many projectiles the
  // checkpoint holds; the collision after it is weighed at its first check,
  // where its own time step, and so its steps to the cap, are known
  double pace = 0.0;  // wall time per particle-step of this run's collisions (0: none yet)
  // SIGTERM, SIGINT or --stop-at, if one of them asks to stop now
  const auto stop_reason = [&]() -> std::optional<std::string> {
    if (const int sig = StopSignals::received()) return std::string(signal_name(sig));
    if (opt.stop_at && opt.stop_at->used() >= opt.stop_at->seconds) {
      char msg[120];
      std::snprintf(msg, sizeof msg, "--stop-at %g s, %.1f s used", opt.stop_at->seconds, opt.stop_at->used());
      return std::string(msg);
    }
    return std::nullopt;
  };
  std::optional<std::string> pause_reason;
  std::uint32_t checkpointed = resume ? resume->projectiles_used : 0;
  bool weighed = false;  // the collision in progress was weighed already
  auto last_save = clock::now();  // of the collision in progress (--collision-save-every), or its start
  GrowthCallbacks cb;
  cb.on_stage = [&](const GrowthState& st) {
    const double wall = std::chrono::duration<double>(clock::now() - t0).count();
    pace = seconds_per_particle_step(st.records, this_run, plan.M, wall);
    checkpointed = st.projectiles_used;
    weighed = false;
    last_save = clock::now();
    if (keep_stages) res.stages.stages.push_back(stage_projectile(st.aggregate));
    if (st.projectiles_used < plan.C) {
      // the stages go first, so that they are never behind the state
      if (keep_stages) io::write_library_stages(stages_partial, res.stages, g.engine.density);
      io::write_checkpoint(partial, st.aggregate,
                           metadata(g, opt, st, wall_before + wall, cpu_total(cpu_before, c0), false),
                           checkpoint_whole);
      checkpoint_whole = true;
      stage_print = checkpoint_fingerprint(st.aggregate);
    }
    io::remove_collision_snapshot(in_progress);  // of a collision now done (or of another run)
    if (st.records.size() <= this_run.first) return;  // no collision of this run yet
    if (!opt.quiet) {
      const CollisionRecord& r = st.records.back();
      if (plan.mode == GrowthMode::sticking) {
        std::fprintf(stderr, "%s %u/%u N=%zu stuck (misses %u) wall %.1f s\n", opt.label.c_str(), r.index,
                     plan.C - 1, st.aggregate.size(), r.misses, wall);
      } else {
        // only collisions take steps; with the settle criterion also the
        // time left if the collisions to come all ran to the cap
        std::string eta = "eta " + readable_duration(remaining_seconds(st.records, this_run, plan.M, plan.C, wall));
        if (!g.collision.fixed_duration)
          eta += " (" +
                 readable_duration(
                     remaining_seconds_at_cap(st.records, this_run, plan.M, plan.C, wall, g.collision.max_time)) +
                 " at the cap)";
        std::fprintf(stderr,
                     "%s %u/%u N=%zu v=%.3g cm/s t=%.4g s steps=%llu %s retries=%u contacts=%u wall %.1f s %s\n",
                     opt.label.c_str(), r.index, plan.C - 1, st.aggregate.size(), r.speed, r.simulated_time,
                     static_cast<unsigned long long>(r.steps), r.settled ? "settled" : "ran to max_time", r.retries,
                     r.contacts, wall, eta.c_str());
      }
    }
    if (st.projectiles_used >= plan.C) return;
    // a limit passed: --stop-after's test, and --stop-before's where no
    // collision can fit (sequential sticking has no collisions to weigh)
    const auto passed = [&](const char* option, const std::optional<GrowthRunOptions::TimeLimit>& limit) {
      if (!limit) return;
      const double used = limit->used();
      if (used < limit->seconds) return;
      char msg[160];
      std::snprintf(msg, sizeof msg, "%s %g s, %.1f s used", option, limit->seconds, used);
      stop(msg, st.projectiles_used);
    };
    passed("--stop-after", opt.stop_after);
    passed("--stop-before", opt.stop_before);
    if (const auto why = stop_reason()) stop(*why, st.projectiles_used);
  };
  cb.pause = [&](const CollisionCheck&) { return (pause_reason = stop_reason()).has_value(); };
  // the collision in progress beside the checkpoint it starts from, as a stop keeps it
  const auto write_in_progress = [&](const CollisionSnapshot& snap) {
    if (snap.index != checkpointed) throw std::logic_error("growth: a stopped collision is not the one after the checkpoint");
    const double wall = std::chrono::duration<double>(clock::now() - t0).count();
    nlohmann::ordered_json meta;
    meta["program"] = "dustagg";
    meta["version"] = version;
    meta["projectiles_used"] = checkpointed;
    meta["checkpoint"] = stage_print;
    meta["wall_time_s"] = wall_before + wall;
    const std::optional<double> cpu = cpu_total(cpu_before, c0);
    meta["cpu_time_s"] = cpu ? nlohmann::ordered_json(*cpu) : nlohmann::ordered_json(nullptr);
    meta["config"] = opt.config;
    io::write_collision_snapshot(in_progress, snap, meta);
  };
  // --collision-save-every: the same, without stopping, every so often inside
  // a long collision (counted from its start or the last save), so that a
  // kill (SIGKILL, a crash, a lost node) loses at most that much of it. A save
  // that fails (a full disk, a file server gone for a while) only warns: a
  // failure at any point of it leaves the last save's pair whole
  // (io/collision_snapshot_file.hpp), the run goes on, and the next save is
  // tried as due, so the run is not lost for the sake of its insurance.
  if (opt.collision_save_every > 0.0) {
    cb.save.due = [&](const CollisionCheck&) {
      return std::chrono::duration<double>(clock::now() - last_save).count() >= opt.collision_save_every;
    };
    cb.save.write = [&](const CollisionSnapshot& snap) {
      try {
        write_in_progress(snap);
      } catch (const std::runtime_error& e) {  // a write's failure (a logic_error is a bug: it ends the run)
        std::fprintf(stderr,
                     "dustagg: warning: %s could not save collision %u at step %llu (%s); the run goes on (a kill "
                     "now loses the collision back to its last save that worked, or its start), and tries again "
                     "in %g s (--collision-save-every)\n",
                     opt.label.c_str(), snap.index, static_cast<unsigned long long>(snap.steps), e.what(),
                     opt.collision_save_every);
      }
      last_save = clock::now();
    };
  }
  const auto weigh = [&](const CollisionCheck& c) {
    // the first check of the first attempt; a run's first collision has no pace and always runs
    if (weighed || c.attempt != 0) return;
    weighed = true;
    if (pace == 0.0) return;
    const double used = opt.stop_before->used();
    const double next = static_cast<double>(c.max_steps - std::min(c.steps, c.max_steps)) *
                        static_cast<double>(c.spheres->size()) * pace;
    if (used + next > opt.stop_before->seconds) {
      char msg[200];
      std::snprintf(msg, sizeof msg,
                    "--stop-before %g s: %.1f s used, the next collision %.1f s at the cap (dt = %.6g s)",
                    opt.stop_before->seconds, used, next, c.dt);
      stop(msg, checkpointed);  // the collision in progress is dropped: the checkpoint is before it
    }
  };
  const bool show_progress = !opt.quiet && opt.progress_every > 0.0 && plan.mode != GrowthMode::sticking;
  CollisionProgressLine progress(opt.label, opt.progress_every, plan.C - 1);
  if (opt.stop_before || show_progress)
    cb.on_progress = [&](const CollisionCheck& c) {
      if (opt.stop_before) weigh(c);
      if (!show_progress) return;
      // the collision in progress is the one after the checkpoint's stage
      if (auto line = progress.at(c, checkpointed, std::chrono::duration<double>(clock::now() - t0).count()))
        std::fprintf(stderr, "%s\n", line->c_str());
    };
  try {
    res.state = grow(plan, g.engine, g.collision, cb, std::move(resume), going_on ? &going_on->snapshot : nullptr);
  } catch (const CollisionPaused& p) {
    try {
      write_in_progress(p.snapshot);
    } catch (const std::runtime_error& e) {  // an error (exit 1), but one that says what is kept
      throw std::runtime_error("stopped (" + pause_reason.value_or("asked to") + ") in collision " +
                               std::to_string(p.snapshot.index) + ", which could not be saved (" + e.what() +
                               "); the checkpoint " + partial + " is kept: the same command" +
                               (opt.resume ? "" : " with --resume") +
                               " goes on from it (inside that collision from its last save that worked, if any)");
    }
    throw GrowthStopped("stopped (" + pause_reason.value_or("asked to") + ") in collision " +
                        std::to_string(p.snapshot.index) + " of " + std::to_string(plan.C - 1) + ", at step " +
                        std::to_string(p.snapshot.steps) + " of its attempt " + std::to_string(p.snapshot.attempt + 1) +
                        "; the checkpoint " + partial + " and the collision in progress " + in_progress +
                        " are kept: the same command" + (opt.resume ? "" : " with --resume") +
                        " goes on from that step");
  }
  res.wall_seconds = std::chrono::duration<double>(clock::now() - t0).count();
  io::write_aggregate(g.output, res.state.aggregate,
                      metadata(g, opt, res.state, wall_before + res.wall_seconds, cpu_total(cpu_before, c0), true));
  if (g.snapshots && keep_stages)
    io::write_library_stages(g.output + ".stages.txt", res.stages, g.engine.density);
  return res;
}

void prepare_output_path(const std::string& output) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path name = fs::path(output).filename();
  if (fs::is_directory(output, ec) || name.empty() || name == "." || name == "..")
    throw ConfigError("output.path", "\"" + output + "\"", "a directory: give the aggregate's file, e.g. " +
                                                           (fs::path(output) / "aggregate.txt").string());
  const fs::path dir = fs::path(output).parent_path();
  if (dir.empty()) return;  // the working directory
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw ConfigError("output.path", "\"" + output + "\"", "its directory " + dir.string() + " is a file");
  fs::create_directories(dir, ec);  // nothing if it is there; two array tasks may make it at once
  if (ec && !fs::is_directory(dir))
    throw ConfigError("output.path", "\"" + output + "\"",
                      "cannot make its directory " + dir.string() + ": " + ec.message());
}

void remove_checkpoint(const std::string& output) {
  const std::string partial = output + ".partial";
  const std::string prev = io::previous_checkpoint(partial);
  std::filesystem::remove(prev);  // first: only ever wanted beside a torn checkpoint
  std::filesystem::remove(prev + ".json");
  std::filesystem::remove(partial);
  std::filesystem::remove(partial + ".json");
  std::filesystem::remove(partial + ".stages");
  io::remove_collision_snapshot(partial + ".collision");
}

}  // namespace dustagg::cli
