#pragma once
// The configuration set-up the growth studies share (settle_study,
// settle_criteria, timestep_study, closure_study): a config file (optional) plus --set
// overrides plus the seed, read as `dustagg grow` reads it, unknown keys
// rejected, growth by collisions required, and the fragment library loaded
// when the plan needs one.
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/config.hpp"
#include "core/error.hpp"
#include "growth/fragment_library.hpp"
#include "growth/grow.hpp"
#include "growth/collision.hpp"
#include "io/aggregate_file.hpp"
#include "io/growth_records.hpp"
#include "io/json_util.hpp"
#include "io/library_file.hpp"
#include "io/read_growth_config.hpp"

namespace dustagg::bench {

struct StudySetup {
  Config cfg;
  io::GrowthConfig g;
  GrowthPlan plan;                        // plan.library points into `library`
  std::optional<FragmentLibrary> library;
};

// `extra` are applied after `sets` and the seed (the study's own settings).
// Heap-allocated: plan.library points into the object.
inline std::unique_ptr<StudySetup> setup_study(const std::string& config_file, const std::vector<std::string>& sets,
                                               int seed, const std::vector<std::string>& extra,
                                               const std::string& study) {
  auto s = std::make_unique<StudySetup>();
  s->cfg = config_file.empty() ? Config{} : Config::from_file(config_file);
  for (const auto& v : sets) s->cfg.set(v);
  s->cfg.set("growth.seed=" + std::to_string(seed));
  for (const auto& v : extra) s->cfg.set(v);
  s->g = io::read_growth_config(s->cfg);
  s->cfg.reject_unknown();
  if (s->g.plan.mode != GrowthMode::collisions)
    throw ConfigError("growth.mode", to_string(s->g.plan.mode), "the " + study + " grows by collisions");
  s->plan = s->g.plan;
  s->library = io::library_for(s->plan, s->g.library_dir, s->g.engine.density);
  if (s->library) s->plan.library = &*s->library;
  return s;
}

// The options the growth studies share (--out and --settle-until: settle_study and
// settle_criteria only); parse_common takes
// argument i (and its value) if it is one of them.
struct CommonArgs {
  std::string out, config_file;
  int seeds = 1, first_seed = 1;
  std::uint32_t settle_until = 0;  // grow with the configured settle criterion up to this N, then compare
  std::vector<std::string> sets;
};

inline bool parse_common(CommonArgs& a, int argc, char** argv, int& i) {
  const std::string s = argv[i];
  auto value = [&]() -> std::string {
    if (i + 1 >= argc) throw ConfigError(s, "(nothing)", "needs a value");
    return argv[++i];
  };
  if (s == "--out") a.out = value();
  else if (s == "--seeds") a.seeds = std::atoi(value().c_str());
  else if (s == "--first-seed") a.first_seed = std::atoi(value().c_str());
  else if (s == "--set") a.sets.push_back(value());
  else if (s == "--settle-until") a.settle_until = static_cast<std::uint32_t>(std::atoi(value().c_str()));
  else if (!s.empty() && s[0] != '-') a.config_file = s;
  else return false;
  return true;
}

inline void check_common(const CommonArgs& a) {
  if (a.out.empty()) throw ConfigError("--out", "(missing)", "a directory for the grown aggregates");
  if (a.seeds < 1) throw ConfigError("--seeds", std::to_string(a.seeds), "must be >= 1");
}

// --settle-until N0: the first N0 monomers grown by the configured settle
// criterion (not compared); nothing when N0 = 0.
// Throws unless --settle-until N0 leaves collisions to compare: a multiple of
// growth.M below growth.N (0: not given).
inline void check_settle_until(const GrowthPlan& plan, std::uint32_t settle_until) {
  if (settle_until != 0 && (settle_until % plan.M != 0 || settle_until >= plan.N))
    throw ConfigError("--settle-until", std::to_string(settle_until),
                      "must be a multiple of growth.M and smaller than growth.N = " + std::to_string(plan.N));
}

inline std::optional<GrowthState> settle_start(const StudySetup& su, std::uint32_t settle_until) {
  if (settle_until == 0) return std::nullopt;
  const GrowthPlan& plan = su.plan;
  check_settle_until(plan, settle_until);
  GrowthPlan first = plan;
  first.C = settle_until / plan.M;
  first.N = first.C * plan.M;
  CollisionSettings settle = su.g.collision;
  settle.fixed_duration = false;
  return grow(first, su.g.engine, settle);
}

// Grows seeds first_seed .. first_seed + seeds - 1 as configured and hands
// each collision's starting point (the aggregate before it, the projectile
// index p and the projectile drawn for it) to `each`, which runs whatever the
// study compares; the growth itself goes on with the configured criterion.
using CollisionHook = std::function<void(const StudySetup&, int seed, const GrowthState&, std::uint32_t p,
                                         const Projectile&)>;
inline void for_each_collision(const CommonArgs& a, const std::string& study, const CollisionHook& each) {
  for (int seed = a.first_seed; seed < a.first_seed + a.seeds; ++seed) {
    const auto su = setup_study(a.config_file, a.sets, seed, {}, study);
    GrowthCallbacks cb;
    cb.on_stage = [&](const GrowthState& st) {
      if (st.projectiles_used >= su->plan.C) return;
      const std::uint32_t p = st.projectiles_used;
      each(*su, seed, st, p, draw_projectile(su->plan, p));
    };
    grow(su->plan, su->g.engine, su->g.collision, cb);
  }
}

// The study's fixed-duration aggregate with the metadata of `dustagg grow`.
inline void write_study_aggregate(const std::string& path, const std::string& program, const StudySetup& su,
                                  const GrowthState& st, double wall, std::uint32_t settle_until) {
  nlohmann::ordered_json j;
  j["program"] = program;
  j["complete"] = true;
  j["settle_until"] = settle_until;  // > 0: the first settle_until monomers grown by the settle criterion alone
  j["seed"] = su.plan.seed;
  j["N"] = su.plan.N;
  j["M"] = su.plan.M;
  j["C"] = su.plan.C;
  j["wall_time_s"] = wall;
  j["config"] = to_json(su.cfg.resolved());
  auto recs = nlohmann::ordered_json::array();
  for (const auto& r : st.records) recs.push_back(io::to_json(r));
  j["collisions"] = recs;
  j["metrics"] = io::metrics_json(st.aggregate, su.g.engine.density);
  io::write_aggregate(path, st.aggregate, j);
}

}  // namespace dustagg::bench
