#include "growth/grow.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "core/error.hpp"

namespace dustagg {

const char* to_string(GrowthMode m) { return m == GrowthMode::collisions ? "collisions" : "sticking"; }

GrowthPlan make_plan(std::optional<std::int64_t> n, std::optional<std::int64_t> m, std::optional<std::int64_t> c) {
  const int given = n.has_value() + m.has_value() + c.has_value();
  if (given < 2)
    throw ConfigError(!n ? "growth.N" : (!m ? "growth.M" : "growth.C"), "missing",
                      "give at least two of N, M, C (N = C M)");
  auto check_positive = [](const char* key, std::int64_t v) {
    if (v < 1 || v > 10000000) throw ConfigError(key, std::to_string(v), "must be a whole number from 1 to 10000000");
  };
  if (n) check_positive("growth.N", *n);
  if (m) check_positive("growth.M", *m);
  if (c) check_positive("growth.C", *c);
  if (!n) n = *m * *c;
  if (!c) {
    if (*n % *m != 0)
      throw ConfigError("growth.M", std::to_string(*m), "must divide N = " + std::to_string(*n) + " (N = C M)");
    c = *n / *m;
  }
  if (!m) {
    if (*n % *c != 0)
      throw ConfigError("growth.C", std::to_string(*c), "must divide N = " + std::to_string(*n) + " (N = C M)");
    m = *n / *c;
  }
  if (*n != *m * *c)
    throw ConfigError("growth.N", std::to_string(*n),
                      "must equal C M = " + std::to_string(*c) + " x " + std::to_string(*m));
  GrowthPlan p;
  p.N = static_cast<std::uint32_t>(*n);
  p.M = static_cast<std::uint32_t>(*m);
  p.C = static_cast<std::uint32_t>(*c);
  return p;
}

Projectile draw_projectile(const GrowthPlan& plan, std::uint32_t p) {
  Rng rng({plan.seed, p, 0x70726f6aULL});  // "proj"
  if (plan.M == 1) return monomer_projectile(plan.radii, rng);
  if (!plan.library) throw ConfigError("growth.library", "missing", "fragment projectiles (M > 1) need a library");
  return plan.library->draw(plan.M, rng);
}

GrowthState grow(const GrowthPlan& plan, const EngineConfig& engine, const CollisionSettings& collision,
                 const GrowthCallbacks& callbacks, std::optional<GrowthState> resume,
                 const CollisionSnapshot* collision_in_progress) {
  validate(engine);
  validate(collision);
  validate(plan.radii);
  GrowthState st;
  if (resume) {
    st = std::move(*resume);
    // a checkpoint torn by a crash, or from another plan, must not be continued
    if (st.projectiles_used < 1 || st.projectiles_used > plan.C ||
        st.aggregate.size() != static_cast<std::size_t>(st.projectiles_used) * plan.M ||
        st.records.size() != st.projectiles_used - 1)
      throw ConfigError("--resume", std::to_string(st.aggregate.size()) + " spheres after " +
                                        std::to_string(st.projectiles_used) + " projectiles",
                        "the checkpoint is inconsistent with the plan (N = " + std::to_string(plan.N) +
                            ", M = " + std::to_string(plan.M) + "); remove it and start again");
  } else {
    const Projectile first = draw_projectile(plan, 0);
    const bool at_rest = plan.mode == GrowthMode::sticking;  // sticking has no dynamics: no velocities
    const std::int32_t body = plan.weld && first.size() > 1 ? 0 : -1;  // the initial target is welded too
    for (std::size_t k = 0; k < first.size(); ++k)
      st.aggregate.add(first.pos[k], first.radius[k], engine.density, at_rest ? Vec3{} : first.vel[k],
                       at_rest ? Vec3{} : first.omega[k], body);
    st.aggregate.translate(st.aggregate.centre_of_mass());
    st.projectiles_used = 1;
    if (callbacks.on_stage) callbacks.on_stage(st);
  }
  if (collision_in_progress && (plan.mode == GrowthMode::sticking || st.projectiles_used >= plan.C))
    throw std::invalid_argument("grow: a collision in progress, but no collision comes next");
  while (st.projectiles_used < plan.C) {
    const std::uint32_t p = st.projectiles_used;
    const Projectile proj = draw_projectile(plan, p);
    if (plan.mode == GrowthMode::sticking) {
      st.records.push_back(stick(st.aggregate, proj, engine.density, plan.seed, p, plan.weld));
    } else {
      st.records.push_back(collide(st.aggregate, proj, engine, collision, plan.seed, p, callbacks.on_progress,
                                   plan.weld, callbacks.pause, std::exchange(collision_in_progress, nullptr),
                                   callbacks.save));
    }
    st.projectiles_used = p + 1;
    if (callbacks.on_stage) callbacks.on_stage(st);
  }
  return st;
}

}  // namespace dustagg
