// The two sliding laws through the full engine. The paper's kinetic law holds
// no tangential load below mu_s F_el in discrete time: an isolated contact
// chatters, a calm aggregate creeps at a rate ~ dt (results/validation, study
// d). The spring law holds both still, and slides as the kinetic law does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "growth/rigid_motion.hpp"
#include "integrator/engine.hpp"
#include "integrator/engine_config.hpp"
#include "io/aggregate_file.hpp"
#include "physics/van_der_waals.hpp"

using namespace dustagg;

namespace {
constexpr double r0 = 1e-5;
constexpr double rho = 2.25;

EngineConfig config(SlidingLaw law) {
  EngineConfig cfg;
  cfg.exact_pairs = true;
  cfg.contact.sliding_law = law;
  return cfg;
}

// Two equal spheres on x touching at the overlap where the unloading spring
// balances the van der Waals pull, slipping along y at relative speed `slip`.
struct Pair {
  SphereStore s;
  EngineSettings es;
};
Pair slipping_pair(SlidingLaw law, double slip) {
  Pair p;
  p.s.add({0, 0, 0}, r0, rho);
  p.es = resolve(config(law), p.s, 1.0);
  const ContactParams& c = p.es.contact;
  const double delta = 2.0 * vdw::force(c.h_min, r0, r0, c.hamaker) / c.k_out();
  p.s.add({2.0 * r0 - delta, 0, 0}, r0, rho);
  p.s.vel[0] = {0, -0.5 * slip, 0};
  p.s.vel[1] = {0, 0.5 * slip, 0};
  return p;
}

// Slip velocity at the contact of spheres 0 and 1 (paper_contact.hpp's v_t).
Vec3 slip_velocity(const SphereStore& s) {
  const Vec3 d = s.pos[1] - s.pos[0];
  const double dist = norm(d);
  const Vec3 n = d / dist;
  const double q = dist / (s.radius[0] + s.radius[1]);
  const Vec3 r_ai = n * (q * s.radius[0]), r_aj = n * (-q * s.radius[1]);
  const Vec3 dv = s.vel[1] - s.vel[0];
  return dv - dot(dv, n) * n - cross(s.omega[0], r_ai) + cross(s.omega[1], r_aj);
}

// Largest |v_t| over the last `last` of n steps.
double late_slip(SlidingLaw law, double slip, std::uint64_t n, std::uint64_t last) {
  Pair p = slipping_pair(law, slip);
  Engine e(p.s, p.es);
  e.run(n - last);
  double m = 0.0;
  for (std::uint64_t k = 0; k < last; ++k) {
    e.run(1);
    m = std::max(m, norm(slip_velocity(e.spheres())));
  }
  return m;
}
}  // namespace

// A slip well below what friction stops within a step or two: the kinetic law
// leaves the contact chattering (|v_t| ~ mu_s F_el dt / m_t), the spring law
// brings it to rest.
TEST(SlidingLaw, SpringBringsAnIsolatedContactToRestWhereKineticChatters) {
  const std::uint64_t n = 40000, last = 200;  // ~1.7e-6 s, ~25 tangential periods
  const double kinetic = late_slip(SlidingLaw::kinetic, 1e-3, n, last);
  const double spring = late_slip(SlidingLaw::spring, 1e-3, n, last);
  EXPECT_GT(kinetic, 1e-5);  // cm/s
  EXPECT_LT(spring, 1e-4 * kinetic);
}

// While a contact slides, the spring law applies the paper's mu_s F_el (once
// the spring has stretched to it, a few steps): the slip decelerates as with
// the kinetic law.
TEST(SlidingLaw, SpringSlidesLikeTheKineticLaw) {
  const std::uint64_t n = 800;  // ~70% of the slip gone at 1 cm/s
  double change[2];
  int k = 0;
  for (SlidingLaw law : {SlidingLaw::kinetic, SlidingLaw::spring}) {
    Pair p = slipping_pair(law, 1.0);
    const double v0 = norm(slip_velocity(p.s));
    Engine e(p.s, p.es);
    e.run(n);
    change[k++] = v0 - norm(slip_velocity(e.spheres()));
  }
  EXPECT_GT(change[0], 0.1);                                // cm/s: it does slow down
  EXPECT_LT(change[0], 0.9);                                // and still slides
  EXPECT_NEAR(change[1] / change[0], 1.0, 0.01);
}

// A calm aggregate (the end state of a fixed-duration growth to N = 20, set at
// rest): from 5e-6 to 1e-5 s the kinetic law creeps (~1.4e-4 r0 per 1e-5 s at
// c = 0.01), the spring law does not move and its internal motion dies out.
TEST(SlidingLaw, SpringHoldsACalmAggregateThatTheKineticLawCreeps) {
  const std::string file = std::string(DUSTAGG_SOURCE_DIR) + "/tests/engine/data/calm_N20.txt";
  double drift[2], energy[2];
  int k = 0;
  for (SlidingLaw law : {SlidingLaw::kinetic, SlidingLaw::spring}) {
    SphereStore s = io::read_aggregate_state(file, rho);
    for (std::size_t i = 0; i < s.size(); ++i) s.vel[i] = s.omega[i] = Vec3{};
    EngineConfig cfg = config(law);
    cfg.exact_pairs = false;
    const EngineSettings es = resolve(cfg, s, 2.22);
    Engine e(s, es);
    e.run(static_cast<std::uint64_t>(5e-6 / es.dt));
    const std::vector<Vec3> mid = e.spheres().pos;
    e.run(static_cast<std::uint64_t>(5e-6 / es.dt));
    drift[k] = non_rigid_displacement(mid, e.spheres().pos) / reference_radius(s);
    energy[k++] = rigid_motion(e.spheres()).kinetic_internal_centres;
  }
  EXPECT_GT(drift[0], 3e-5);  // r0
  EXPECT_LT(drift[1], 1e-2 * drift[0]);
  EXPECT_GT(energy[0], 1e-23);  // erg
  EXPECT_LT(energy[1], 1e-4 * energy[0]);
}
