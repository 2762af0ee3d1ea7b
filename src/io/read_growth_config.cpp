#include "io/read_growth_config.hpp"

#include "core/error.hpp"
#include "io/read_engine_config.hpp"

namespace dustagg::io {


GrowthConfig read_growth_config(Config& cfg) {
  GrowthConfig g;
  g.engine = read_engine_config(cfg);
  const auto n = cfg.has("growth.N") ? std::optional<std::int64_t>(cfg.integer("growth.N", 0)) : std::nullopt;
  const auto m = cfg.has("growth.M") ? std::optional<std::int64_t>(cfg.integer("growth.M", 0)) : std::nullopt;
  const auto c = cfg.has("growth.C") ? std::optional<std::int64_t>(cfg.integer("growth.C", 0)) : std::nullopt;
  if (!n && !m && !c) {
    g.plan = make_plan(30, 1, std::nullopt);  // the small default: 30 monomers
  } else if (!m && (n.has_value() != c.has_value())) {
    g.plan = make_plan(n, 1, c);  // M defaults to monomers
  } else {
    g.plan = make_plan(n, m, c);
  }
  // record what was resolved
  cfg.set("growth.N=" + std::to_string(g.plan.N));
  cfg.set("growth.M=" + std::to_string(g.plan.M));
  cfg.set("growth.C=" + std::to_string(g.plan.C));
  cfg.integer("growth.N", 0);
  cfg.integer("growth.M", 0);
  cfg.integer("growth.C", 0);

  g.collision.temperature = cfg.number("growth.T", g.collision.temperature);
  const std::int64_t seed = cfg.integer("growth.seed", 1);
  if (seed < 0) throw ConfigError("growth.seed", std::to_string(seed), "must be a whole number >= 0");
  g.plan.seed = static_cast<std::uint64_t>(seed);
  const std::string mode = cfg.string("growth.mode", "collisions");
  if (mode == "collisions") g.plan.mode = GrowthMode::collisions;
  else if (mode == "sticking") g.plan.mode = GrowthMode::sticking;
  else throw ConfigError("growth.mode", "\"" + mode + "\"", "allowed: \"collisions\", \"sticking\"");
  g.library_dir = cfg.string("growth.library", "");
  g.plan.weld = cfg.boolean("growth.weld", false);  // M = 1: monomers stay free spheres (nothing to weld)
  if (g.plan.M > 1 && g.library_dir.empty())
    throw ConfigError("growth.library", "\"\"", "fragment projectiles (M > 1) need a library directory (dustagg library)");

  g.plan.radii.kind = parse_radius_kind("monomer.distribution", cfg.string("monomer.distribution", "lognormal"));
  g.plan.radii.r0 = cfg.number("monomer.r0", g.plan.radii.r0);
  g.plan.radii.sigma = cfg.number("monomer.sigma", g.plan.radii.sigma);
  validate(g.plan.radii);

  CollisionSettings& cs = g.collision;
  const std::string duration = cfg.string("collision.duration", "settle");
  if (duration == "fixed") cs.fixed_duration = true;
  else if (duration != "settle") throw ConfigError("collision.duration", "\"" + duration + "\"", "allowed: \"settle\", \"fixed\"");
  cs.max_time = cfg.number("collision.max_time", cs.max_time);
  cs.settle_window = cfg.number("collision.settle_window", cs.settle_window);
  cs.settle_energy = cfg.number("collision.settle_energy", cs.settle_energy);
  cs.near_gap = cfg.number("collision.near_gap", cs.near_gap);
  const std::int64_t every = cfg.integer("collision.check_every", static_cast<std::int64_t>(cs.check_every));
  if (every < 1) throw ConfigError("collision.check_every", std::to_string(every), "must be >= 1");
  cs.check_every = static_cast<std::uint64_t>(every);
  if (auto g0 = cfg.optional_number("collision.initial_gap")) {
    if (*g0 < 0.0) throw ConfigError("collision.initial_gap", number_text(*g0), "must be >= 0 [cm]");
    cs.initial_gap = *g0;
  }
  const std::int64_t retries = cfg.integer("collision.max_retries", cs.max_retries);
  if (retries < 0 || retries > 1000000)
    throw ConfigError("collision.max_retries", std::to_string(retries), "must be a whole number from 0 to 1000000");
  cs.max_retries = static_cast<int>(retries);
  cs.connect_factor = cfg.number("collision.connect_factor", cs.connect_factor);
  validate(cs);

  g.output = cfg.string("output.path", g.output);
  if (g.output.empty()) throw ConfigError("output.path", "\"\"", "must name a file");
  g.snapshots = cfg.boolean("output.snapshots", false);
  return g;
}

}  // namespace dustagg::io
