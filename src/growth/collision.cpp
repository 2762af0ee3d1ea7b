#include "growth/collision.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "growth/aim.hpp"
#include "growth/ballistic_sticking.hpp"
#include "growth/connectivity.hpp"
#include "growth/rigid_motion.hpp"
#include "growth/settle_criterion.hpp"
#include "growth/thermal_speed.hpp"
#include "growth/welding.hpp"
#include "integrator/engine.hpp"
#include "physics/van_der_waals.hpp"

namespace dustagg {

void validate(const CollisionSettings& c) {
  require_positive("growth.T", c.temperature);
  require_positive("collision.max_time", c.max_time);
  require_positive("collision.settle_window", c.settle_window);
  require_positive("collision.settle_energy", c.settle_energy);
  require_non_negative("collision.near_gap", c.near_gap);
  if (c.check_every < 1) throw ConfigError("collision.check_every", std::to_string(c.check_every), "must be >= 1");
  if (c.max_retries < 0) throw ConfigError("collision.max_retries", std::to_string(c.max_retries), "must be >= 0");
  if (!(c.connect_factor >= 1.0)) throw ConfigError("collision.connect_factor", number_text(c.connect_factor), "must be >= 1");
  if (std::isnan(c.initial_gap)) throw ConfigError("collision.initial_gap", "nan", "must be a number [cm]");
}

double target_radius(const SphereStore& s) {
  const Vec3 c = s.centre_of_mass();
  double r = 0.0;
  for (const auto& x : s.pos) r = std::max(r, norm(x - c));
  return r;
}

namespace {

void recentre(SphereStore& s) { s.translate(s.centre_of_mass()); }

}  // namespace

CollisionRecord stick(SphereStore& target, const Projectile& proj, double density, std::uint64_t seed,
                      std::uint32_t index, bool weld) {
  Rng rng({seed, index, 0});
  const StickResult pl = stick_projectile(target.pos, target.radius, proj.pos, proj.radius, rng);
  const std::int32_t id = weld && proj.size() > 1 ? next_body_id(target) : -1;
  for (std::size_t k = 0; k < proj.size(); ++k) target.add(pl.positions[k], proj.radius[k], density, {}, {}, id);
  recentre(target);
  CollisionRecord rec;
  rec.index = index;
  rec.misses = pl.misses;
  rec.offset = pl.offset;
  rec.target_radius = pl.target_radius;
  rec.settled = true;
  return rec;
}

CollisionPaused::CollisionPaused(CollisionSnapshot s)
    : std::runtime_error("collision " + std::to_string(s.index) + " stopped after " + std::to_string(s.steps) +
                         " steps of attempt " + std::to_string(s.attempt + 1)),
      snapshot(std::move(s)) {}

CollisionRecord collide(SphereStore& target, const Projectile& proj, const EngineConfig& engine,
                        const CollisionSettings& settings, std::uint64_t seed, std::uint32_t index,
                        const CollisionProgress& progress, bool weld, const CollisionPause& pause,
                        const CollisionSnapshot* resume, const CollisionSave& save) {
  validate(settings);
  if (resume && resume->index != index)
    throw std::invalid_argument("collide: the snapshot is of collision " + std::to_string(resume->index) +
                                ", not of collision " + std::to_string(index));
  const SphereStore before = target;
  const std::int32_t proj_body = weld && proj.size() > 1 ? next_body_id(before) : -1;
  CollisionRecord rec;
  rec.index = index;
  if (resume) rec = resume->record;
  const double m_p = proj.mass(engine.density);
  bool first_check = true;  // of this call: never paused at (collision.hpp, CollisionPause)
  for (std::uint32_t attempt = resume ? resume->attempt : 0;; ++attempt) {
    const CollisionRecord rec_before = rec;  // the record at the start of this attempt (a snapshot's)
    target = before;
    Rng rng({seed, index, attempt});
    const double m_t = target.total_mass();
    const double v = maxwell_speed(rng, settings.temperature, m_p);
    double r_min = target.min_radius();
    for (double r : proj.radius) r_min = std::min(r_min, r);
    const double g0 = settings.initial_gap >= 0.0 ? settings.initial_gap : r_min;
    const StickResult pl = stick_projectile(target.pos, target.radius, proj.pos, proj.radius, rng, g0);
    rec.misses += pl.misses;
    rec.speed = v;
    rec.offset = pl.offset;
    rec.target_radius = pl.target_radius;

    const Vec3 v_proj = pl.direction * (v * m_t / (m_t + m_p));
    const Vec3 v_targ = pl.direction * (-v * m_p / (m_t + m_p));
    for (auto& u : target.vel) u += v_targ;
    for (std::size_t k = 0; k < proj.size(); ++k)
      target.add(pl.start[k], proj.radius[k], engine.density, proj.vel[k] + v_proj, proj.omega[k], proj_body);

    rigid::BodyStore bodies = rebuild_bodies(target);  // from the body ids alone (see collision.hpp)
    const EngineSettings es = resolve(engine, target, v);
    Engine e(target, es, &bodies);
    // The energy to be dissipated is the collision energy plus what cohesion
    // releases on contact (~ one contact's binding energy even for a slow
    // projectile, which vdW accelerates): the threshold's scale is their sum.
    const double e_coll = 0.5 * (m_t * m_p / (m_t + m_p)) * v * v;
    const double r_ref = reference_radius(target);
    const double e_bind = es.contact.cohesion
                              ? std::abs(vdw::potential(es.contact.h_min, r_ref, r_ref, es.contact.hamaker))
                              : 0.0;
    const double scale = e_coll + e_bind;
    const auto max_steps = static_cast<std::uint64_t>(std::ceil(settings.max_time / es.dt));
    const std::uint64_t start_signature = e.contact_signature();
    SettleCriterion criterion({settings.settle_energy, settings.settle_window, settings.near_gap}, es.dt, max_steps,
                              start_signature);
    if (resume && attempt == resume->attempt) {
      ByteReader r(resume->state);
      e.restore_state(r);
      criterion.restore_state(r);
      if (!r.at_end()) throw std::invalid_argument("collide: the snapshot's state is longer than this collision's");
    }
    // the state at a check: what a stop there keeps, or an autosave writes
    const auto snapshot = [&](const Engine& en) {
      CollisionSnapshot snap;
      snap.index = index;
      snap.attempt = attempt;
      snap.steps = en.steps();
      snap.record = rec_before;
      ByteWriter w;
      en.save_state(w);
      criterion.save_state(w);
      snap.state = w.take();
      return snap;
    };
    bool paused = false;
    auto check = [&](const Engine& en) {
      CollisionCheck c;
      c.attempt = attempt;
      c.dt = es.dt;
      c.max_steps = max_steps;
      c.start_signature = start_signature;
      c.time = en.time();
      c.steps = en.steps();
      c.contacts = en.contacts();
      c.signature = en.contact_signature();
      c.internal_energy = rigid_motion(en.spheres()).kinetic_internal_centres;
      c.energy_scale = scale;
      c.spheres = &en.spheres();
      if (progress) progress(c);
      const bool settled = !settings.fixed_duration && criterion.observe(c);
      const bool first = std::exchange(first_check, false);
      if (!settled && !first && pause && pause(c)) paused = true;
      // (the engine stops at once when told to, so this is the state a stop here keeps)
      else if (!settled && save.due && save.due(c)) save.write(snapshot(en));
      return settled || paused;
    };
    e.run(max_steps - std::min(e.steps(), max_steps), settings.check_every, check);
    if (paused) {
      CollisionSnapshot snap = snapshot(e);
      target = before;  // leave the caller's aggregate as it was
      throw CollisionPaused(std::move(snap));
    }
    rec.simulated_time = e.time();
    rec.steps += e.steps();
    rec.dt = es.dt;
    rec.contacts = e.contacts();
    rec.settled = !settings.fixed_duration && criterion.settled();
    if (connected_components(target, settings.connect_factor) == 1) break;
    if (static_cast<int>(attempt) >= settings.max_retries) {
      target = before;  // leave the caller's aggregate as it was
      throw RuntimeFailure("collision " + std::to_string(index) + ": the aggregate was not one connected piece after " +
                           std::to_string(attempt + 1) + " attempts (collision.max_retries = " +
                           std::to_string(settings.max_retries) + ")");
    }
    ++rec.retries;
  }
  recentre(target);
  return rec;
}

}  // namespace dustagg
