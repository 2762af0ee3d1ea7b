// `dustagg grow [CONFIG.toml]`: grows one aggregate (SPEC sections 5-6).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/growth_run.hpp"
#include "cli/stop_options.hpp"
#include "io/config.hpp"
#include "io/json_util.hpp"

namespace dustagg::cli {
namespace {

struct GrowArgs {
  std::string config_file;
  std::vector<std::string> sets;
  std::string n, m, c, t, seed, mode, library, out, extend;
  bool resume = false, quiet = false;
  std::optional<double> stop_after, stop_before, stop_at;
  double progress_every = GrowthRunOptions{}.progress_every;  // its default
  double collision_save_every = GrowthRunOptions{}.collision_save_every;
};

void run(const GrowArgs& a) {
  Config cfg = a.config_file.empty() ? Config{} : Config::from_file(a.config_file);
  // strings (the mode, paths) are taken as they are, numbers parsed
  auto put = [&](const char* key, const std::string& v, bool is_string = false) {
    if (v.empty()) return;
    if (is_string) cfg.set_string(key, v);
    else cfg.set(std::string(key) + "=" + v);
  };
  put("growth.N", a.n);
  put("growth.M", a.m);
  put("growth.C", a.c);
  put("growth.T", a.t);
  put("growth.seed", a.seed);
  put("growth.mode", a.mode, true);
  put("growth.library", a.library, true);
  put("output.path", a.out, true);
  for (const auto& s : a.sets) cfg.set(s);
  const io::GrowthConfig g = io::read_growth_config(cfg);
  cfg.reject_unknown();
  GrowthRunOptions opt;
  opt.label = "[grow seed " + std::to_string(g.plan.seed) + "]";
  opt.quiet = a.quiet;
  opt.progress_every = a.progress_every;
  opt.collision_save_every = a.collision_save_every;
  opt.resume = a.resume;
  opt.extend = a.extend;
  opt.stop_after = GrowthRunOptions::TimeLimit::from_now(a.stop_after);
  opt.stop_before = GrowthRunOptions::TimeLimit::from_now(a.stop_before);
  opt.stop_at = GrowthRunOptions::TimeLimit::from_now(a.stop_at);
  opt.config = to_json(cfg.resolved());
  const GrowthRunResult r = run_growth(g, opt, g.snapshots);
  remove_checkpoint(g.output);  // also one that a run killed right after writing the output left
  if (r.finished_before) return;
  if (!a.quiet)
    std::fprintf(stderr, "%s wrote %s (+ .json): N = %zu in %.1f s\n", opt.label.c_str(), g.output.c_str(),
                 r.state.aggregate.size(), r.wall_seconds);
}

}  // namespace

void add_grow_command(CLI::App& app) {
  auto a = std::make_shared<GrowArgs>();
  auto* sub = app.add_subcommand("grow", "grow one aggregate by sequential collisions or sequential sticking");
  sub->add_option("config", a->config_file, "TOML configuration file (default: the built-in defaults)");
  sub->add_option("--N", a->n, "monomers in the final aggregate (growth.N)");
  sub->add_option("--M", a->m, "monomers per projectile (growth.M)");
  sub->add_option("--C", a->c, "number of projectiles (growth.C)");
  sub->add_option("--T", a->t, "temperature [K] (growth.T)");
  sub->add_option("--seed", a->seed, "random seed (growth.seed)");
  sub->add_option("--mode", a->mode, "collisions | sticking (growth.mode)");
  sub->add_option("--library", a->library, "fragment library directory (growth.library)");
  sub->add_option("--out", a->out, "output file (output.path)");
  sub->add_option("--set", a->sets, "override any key, e.g. --set collision.duration=fixed");
  sub->add_flag("--resume", a->resume, "continue from OUT.partial if a previous run was interrupted");
  sub->add_option("--extend", a->extend,
                  "continue the growth in FILE (a grown aggregate or a checkpoint, with its .json) to this N; "
                  "only growth.N, growth.C and output.path may differ from its configuration");
  add_stop_options(sub, a->stop_after, a->stop_before, a->stop_at);
  add_save_option(sub, a->collision_save_every);
  add_progress_option(sub, a->progress_every);
  sub->add_flag("--quiet", a->quiet, "no progress lines");
  sub->callback([a] { run(*a); });
}

}  // namespace dustagg::cli
