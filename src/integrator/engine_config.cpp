#include "integrator/engine_config.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace dustagg {

void validate(const EngineConfig& e) {
  require_positive("material.density", e.density);
  validate(e.contact);
  if (e.fixed_k_in) require_positive("contact.k_in", *e.fixed_k_in);
  require_positive("stiffness.kappa", e.stiffness.kappa);
  require_positive("stiffness.dmax", e.stiffness.dmax);
  require_positive("stiffness.v_floor", e.stiffness.v_floor);
  require_positive("engine.c", e.c);
  if (e.c > 0.2) throw ConfigError("engine.c", number_text(e.c), "must be <= 0.2 (a contact needs many steps)");
  require_positive("engine.cutoff_gap", e.cutoff_gap);
  require_positive("engine.skin", e.skin);
  require_positive("engine.far_gap", e.far_gap);
  require_positive("engine.far_refresh", e.far_refresh);
}

double reference_radius(const SphereStore& spheres) {
  double sum = 0.0;
  for (double r : spheres.radius) sum += r * r * r;
  return std::cbrt(sum / static_cast<double>(spheres.size()));
}

EngineSettings resolve(const EngineConfig& e, const SphereStore& spheres, double speed) {
  EngineSettings s;
  s.contact = e.contact;
  const double r_max = spheres.max_radius();
  s.contact.k_in = e.fixed_k_in ? *e.fixed_k_in : stiffness_k_in(e.stiffness, e.density, r_max, speed);
  s.exact_pairs = e.exact_pairs;
  const double r_ref = reference_radius(spheres);
  s.gap_cutoff = e.cutoff_gap * r_ref;
  s.skin = e.skin * r_ref;
  s.near_gap = e.far_gap >= e.cutoff_gap ? std::numeric_limits<double>::infinity() : e.far_gap * r_ref;
  s.far_refresh = e.far_refresh * r_ref;
  s.dt = reference_time_step(e.c, s.contact, e.stiffness.dmax, spheres.min_radius(), r_max, spheres.min_mass());
  return s;
}

}  // namespace dustagg
