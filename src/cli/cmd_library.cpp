// `dustagg library DIR [CONFIG.toml]`: grows the fragment library (SPEC
// section 5): K aggregates one monomer at a time, every stage kept.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/growth_run.hpp"
#include "cli/stop_options.hpp"
#include "cli/stop_signal.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "io/atomic_file.hpp"
#include "io/config.hpp"
#include "io/growth_records.hpp"
#include "io/json_util.hpp"
#include "io/library_file.hpp"

namespace dustagg::cli {
namespace {

struct LibraryArgs {
  std::string dir, config_file;
  std::vector<std::string> sets;
  long count = 30, size = 300;
  long only = 0;  // grow aggregate `only` alone (1..count); 0: all
  std::string seed, t;
  bool quiet = false;
  std::optional<double> stop_after, stop_before, stop_at;
  double progress_every = GrowthRunOptions{}.progress_every;  // its default
  double collision_save_every = GrowthRunOptions{}.collision_save_every;
};

// Everything the growth of one library aggregate into `output`
// (aggregate_NNN.txt.final) leaves behind: its checkpoint and its own result
// files (.stages.txt with output.snapshots).
void remove_growth_files(const std::string& output) {
  remove_checkpoint(output);
  for (const char* f : {".json", "", ".stages.txt"}) std::filesystem::remove(output + f);
}

void run(const LibraryArgs& a) {
  if (a.count < 1) throw ConfigError("--count", std::to_string(a.count), "must be >= 1");
  if (a.size < 1) throw ConfigError("--size", std::to_string(a.size), "must be >= 1");
  if (a.only < 0 || a.only > a.count)
    throw ConfigError("--only", std::to_string(a.only), "must be an aggregate number from 1 to --count " +
                                                            std::to_string(a.count));
  Config cfg = a.config_file.empty() ? Config{} : Config::from_file(a.config_file);
  cfg.set("growth.N=" + std::to_string(a.size));
  cfg.set("growth.M=1");
  if (!a.seed.empty()) cfg.set("growth.seed=" + a.seed);
  if (!a.t.empty()) cfg.set("growth.T=" + a.t);
  for (const auto& s : a.sets) cfg.set(s);
  io::GrowthConfig g = io::read_growth_config(cfg);
  cfg.reject_unknown();
  if (g.plan.mode != GrowthMode::collisions)
    throw ConfigError("growth.mode", "\"sticking\"", "a fragment library is grown by collisions");
  namespace fs = std::filesystem;
  std::error_code made;
  fs::create_directories(a.dir, made);
  if (!fs::is_directory(a.dir))
    throw ConfigError("dir", "\"" + a.dir + "\"",
                      "the library's directory, which cannot be made" + (made ? ": " + made.message() : std::string()));
  nlohmann::ordered_json meta;
  meta["program"] = "dustagg";
  meta["count"] = a.count;  // of the last run on this directory
  meta["size"] = a.size;
  meta["config"] = to_json(cfg.resolved());
  // A library holds aggregates of one configuration only: an existing one is
  // continued (more aggregates, or those an interrupted run did not finish)
  // only with the same size and configuration.
  const std::string meta_path = (fs::path(a.dir) / "library.json").string();
  if (fs::exists(meta_path)) {
    std::ifstream in(meta_path);
    const nlohmann::json old = nlohmann::json::parse(in, nullptr, false);
    if (old.is_discarded() || !old.is_object() || !old.contains("config"))
      throw ConfigError("library", "\"" + a.dir + "\"",
                        meta_path + " is not a library's metadata (not JSON, or no config); use another directory");
    std::string why;
    if (old.value("size", -1L) != a.size)
      why = "size " + std::to_string(old.value("size", -1L)) + ", here " + std::to_string(a.size);
    else if (const auto d = first_difference(nlohmann::json(meta["config"]), old["config"]))
      why = d->path + " is " + d->b + " there, " + d->a + " here";
    if (!why.empty())
      throw ConfigError("library", "\"" + a.dir + "\"",
                        "holds aggregates made with another size or configuration (" + meta_path + ": " + why +
                            "); use another directory");
  }
  io::write_file_atomically(meta_path, meta.dump(2) + "\n");

  // both limits count from the command's start
  const auto stop_after = GrowthRunOptions::TimeLimit::from_now(a.stop_after);
  const auto stop_before = GrowthRunOptions::TimeLimit::from_now(a.stop_before);
  const auto stop_at = GrowthRunOptions::TimeLimit::from_now(a.stop_at);
  const std::uint64_t base_seed = g.plan.seed;
  // Between the growths too (measuring an aggregate's stages, writing it) a
  // stop signal stops the library, before its next aggregate: each growth's
  // own StopSignals nests in this one.
  const StopSignals signals;
  long written = 0;  // aggregates this run put in the library
  for (long k = 0; k < a.count; ++k) {
    if (a.only != 0 && k + 1 != a.only) continue;
    const std::string path = io::library_aggregate_path(a.dir, static_cast<std::size_t>(k));
    if (fs::exists(path)) {
      if (!a.quiet) std::fprintf(stderr, "[library] %s exists, kept\n", path.c_str());
      // what a run killed right after writing it may have left
      remove_growth_files(path + ".final");
      continue;
    }
    if (const int sig = StopSignals::received())
      throw GrowthStopped(std::string("stopped (") + signal_name(sig) + ") before aggregate " + std::to_string(k + 1) +
                          " of " + std::to_string(a.count) + " (" + std::to_string(written) + " put in " + a.dir +
                          " by this run): the same command grows those still missing");
    io::GrowthConfig gk = g;
    std::uint64_t mix = base_seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(k);
    gk.plan.seed = splitmix64(mix);  // aggregate k's own stream
    gk.output = path + ".final";
    GrowthRunOptions opt;
    opt.label = "[library " + std::to_string(k + 1) + "/" + std::to_string(a.count) + "]";
    opt.quiet = a.quiet;
    opt.progress_every = a.progress_every;
    opt.collision_save_every = a.collision_save_every;
    opt.resume = true;  // an aggregate that an interrupted run left partway goes on from its checkpoint
    opt.stop_after = stop_after;
    opt.stop_before = stop_before;
    opt.stop_at = stop_at;
    opt.config = to_json(cfg.resolved());
    const GrowthRunResult r = [&] {
      try {
        return run_growth(gk, opt, true);
      } catch (const OutputInUse& busy) {
        throw ConfigError("dir", "\"" + a.dir + "\"",
                          "another process is growing its aggregate " + std::to_string(k + 1) + " (" + busy.lock() +
                              "): one library run on a directory at a time, or one aggregate each with --only K");
      }
    }();
    // the stage file is the library aggregate; its sidecar holds the final
    // state's records and the structure metrics of every stage. The sidecar
    // goes first: a stage file (what marks aggregate k as done) never lacks it.
    nlohmann::ordered_json meta_k;
    {
      std::ifstream in(gk.output + ".json");
      meta_k = nlohmann::ordered_json::parse(in);
    }
    auto stage_metrics = nlohmann::ordered_json::array();
    for (std::size_t m = 0; m + 1 < r.stages.stages.size(); ++m) {
      const Projectile& st = r.stages.stages[m];
      SphereStore s;
      for (std::size_t i = 0; i < st.size(); ++i) s.add(st.pos[i], st.radius[i], g.engine.density);
      stage_metrics.push_back(io::metrics_json(s, g.engine.density));
    }
    stage_metrics.push_back(meta_k.at("metrics"));  // the last stage is the final state, measured by run_growth
    meta_k["stage_metrics"] = std::move(stage_metrics);  // [M - 1]: the stage of M monomers
    io::write_file_atomically(path + ".json", meta_k.dump(2) + "\n");
    io::write_library_stages(path, r.stages, g.engine.density);
    // only now that aggregate k is in the library: a run killed before this resumes from the checkpoint
    remove_growth_files(gk.output);
    ++written;
  }
}

}  // namespace

void add_library_command(CLI::App& app) {
  auto a = std::make_shared<LibraryArgs>();
  auto* sub = app.add_subcommand("library", "grow a fragment library: K aggregates by monomers, every stage kept");
  sub->add_option("dir", a->dir, "library directory (created; finished aggregates in it are kept)")->required();
  sub->add_option("config", a->config_file, "TOML configuration file (growth.N and growth.M are set by --size)");
  sub->add_option("--count", a->count, "number of aggregates K")->capture_default_str();
  sub->add_option("--size", a->size, "monomers per aggregate")->capture_default_str();
  sub->add_option("--seed", a->seed, "base seed (growth.seed)");
  sub->add_option("--T", a->t, "temperature [K] (growth.T)");
  sub->add_option("--set", a->sets, "override any key");
  sub->add_option("--only", a->only,
                  "grow aggregate K alone (1..count; its own seed, so the library is the same), e.g. one per "
                  "task of an array job into the same DIR");
  add_stop_options(sub, a->stop_after, a->stop_before, a->stop_at);
  add_save_option(sub, a->collision_save_every);
  add_progress_option(sub, a->progress_every);
  sub->add_flag("--quiet", a->quiet, "no progress lines");
  sub->callback([a] { run(*a); });
}

}  // namespace dustagg::cli
