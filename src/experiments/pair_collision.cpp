#include "experiments/pair_collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "integrator/engine.hpp"
#include "physics/van_der_waals.hpp"

namespace dustagg {

const char* to_string(PairOutcome o) {
  switch (o) {
    case PairOutcome::stuck: return "stuck";
    case PairOutcome::bounced: return "bounced";
    default: return "undecided";
  }
}

void validate(const PairSetup& s) {
  require_positive("r1", s.r1);
  require_positive("r2", s.r2);
  require_positive("speed", s.speed);
  if (std::isnan(s.max_time) || s.max_time == 0.0) throw ConfigError("max_time", number_text(s.max_time), "must be > 0 [s], or < 0 for automatic");
  require_positive("rest_tolerance", s.rest_tolerance);
  require_positive("rest_window", s.rest_window);
  if (!std::isfinite(s.impact_parameter) || s.impact_parameter < 0.0 || s.impact_parameter >= s.r1 + s.r2)
    throw ConfigError("impact_parameter", number_text(s.impact_parameter),
                      "must be in [0, r1 + r2) so that the spheres meet");
  if (!std::isfinite(s.initial_gap)) throw ConfigError("initial_gap", number_text(s.initial_gap), "must be a number [cm]");
  validate(s.engine);
}

PairResult run_pair_collision(const PairSetup& setup) {
  validate(setup);
  PairResult res;
  const double r1 = setup.r1, r2 = setup.r2, sum_r = r1 + r2;
  const double g0 = setup.initial_gap >= 0.0 ? setup.initial_gap : std::min(r1, r2);
  const double b = setup.impact_parameter;

  SphereStore s;
  const double x2 = -std::sqrt((sum_r + g0) * (sum_r + g0) - b * b);
  s.add({0, 0, 0}, r1, setup.engine.density);
  s.add({x2, b, 0}, r2, setup.engine.density);
  const double m1 = s.mass[0], m2 = s.mass[1], mt = m1 + m2;
  s.vel[0] = {-setup.speed * m2 / mt, 0, 0};
  s.vel[1] = {setup.speed * m1 / mt, 0, 0};

  const EngineSettings es = resolve(setup.engine, s, setup.speed);
  res.dt = es.dt;
  res.k_in = es.contact.k_in;

  Engine engine(s, es);
  res.energy_initial = engine.diagnostics().total();
  const Vec3 p0 = s.momentum();
  res.momentum_scale = m1 * norm(s.vel[0]) + m2 * norm(s.vel[1]);

  const double mu = m1 * m2 / mt;
  const double contact_period = 2.0 * constants::pi * std::sqrt(2.0 * mu / es.contact.k_in);
  const auto window_steps = static_cast<std::uint64_t>(std::ceil(setup.rest_window * contact_period / es.dt));
  const double rest_speed = setup.rest_tolerance * setup.speed;

  bool in_contact = false;
  bool first_contact_done = false;
  std::uint64_t calm_steps = 0;
  res.restitution = std::numeric_limits<double>::quiet_NaN();

  auto check = [&](const Engine& e) {
    const SphereStore& st = e.spheres();
    const Vec3 dx = st.pos[1] - st.pos[0];
    const double d = norm(dx);
    const Vec3 n = dx / d;
    const double vn = dot(st.vel[1] - st.vel[0], n);  // > 0: separating
    const double overlap = sum_r - d;
    res.max_overlap = std::max(res.max_overlap, overlap);
    const bool now = overlap > 0.0;
    if (now && !in_contact) {
      ++res.contacts_made;
      if (res.contacts_made == 1) res.impact_normal_speed = -vn;
    }
    if (!now && in_contact && !first_contact_done) {
      first_contact_done = true;
      res.restitution = vn / res.impact_normal_speed;
    }
    in_contact = now;
    if (now) {
      calm_steps = std::abs(vn) < rest_speed ? calm_steps + 1 : 0;
      if (calm_steps >= window_steps) {
        res.outcome = PairOutcome::stuck;
        return true;
      }
      return false;
    }
    calm_steps = 0;
    if (res.contacts_made > 0 && vn > 0.0) {
      const double u = es.contact.cohesion ? vdw::applied_potential(-overlap, r1, r2, es.contact.hamaker, es.contact.h_min) : 0.0;
      if (0.5 * mu * vn * vn + u > 0.0) {
        res.outcome = PairOutcome::bounced;
        return true;
      }
    }
    return false;
  };

  const double max_time = setup.max_time > 0.0 ? setup.max_time : 5.0 * g0 / setup.speed + 1e-5;
  const auto max_steps = static_cast<std::uint64_t>(std::ceil(max_time / es.dt));
  engine.run(max_steps, 1, check);

  const Diagnostics fin = engine.diagnostics();
  res.energy_final = fin.total();
  res.momentum_change = norm(s.momentum() - p0);
  res.final_overlap = sum_r - norm(s.pos[1] - s.pos[0]);
  res.simulated_time = engine.time();
  res.steps = engine.steps();
  return res;
}

}  // namespace dustagg
