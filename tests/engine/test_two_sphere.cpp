// Two-sphere physics through the full engine (integrator + force loop), against
// analytic results.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "experiments/pair_collision.hpp"
#include "integrator/engine.hpp"
#include "integrator/engine_config.hpp"
#include "physics/stiffness.hpp"
#include "support/config_error_key.hpp"

using namespace dustagg;

namespace {
constexpr double r0 = 1e-5;
constexpr double rho = 2.25;

PairSetup elastic_only(double speed, double ratio) {
  PairSetup s;
  s.r1 = r0;
  s.r2 = ratio * r0;
  s.speed = speed;
  s.engine.contact.cohesion = false;
  s.engine.contact.sliding = false;
  s.engine.contact.rolling = false;
  return s;
}
}  // namespace

// Linear hysteretic spring without cohesion: eps = sqrt(k_out/k_in) exactly
// (energy k_in delta_max^2/4 stored on loading, k_out delta_max^2/4 returned).
TEST(TwoSphere, ElasticRestitutionIsSqrtKoutOverKin) {
  for (double ratio : {1.0, 0.5, 0.25}) {
    for (double v : {0.3, 6.1, 60.0, 500.0}) {
      PairSetup s = elastic_only(v, ratio);
      for (double k_ratio : {0.4, 0.9}) {
        s.engine.contact.k_out_over_k_in = k_ratio;
        const PairResult r = run_pair_collision(s);
        ASSERT_EQ(r.outcome, PairOutcome::bounced) << "v " << v << " ratio " << ratio;
        EXPECT_NEAR(r.restitution / std::sqrt(k_ratio), 1.0, 0.01) << "v " << v << " ratio " << ratio;
        EXPECT_LT(r.momentum_change, 4.0 * r.steps * 2.2e-16 * r.momentum_scale);
      }
    }
  }
}

// k_out = k_in, no friction, cohesion on: the system is conservative; the pair
// accelerates into contact, bounces and escapes with its initial energy. The
// speed must exceed the escape speed sqrt(2 |U(h_min)| / mu) (~14 cm/s for two
// 0.1 um grains), else the pair stays bound for ever.
//
// What limits conservation is the kink of the force at contact onset (the
// spring switches on at delta = 0): velocity Verlet then leaves a one-off error
// of second order in c (measured, 40 collisions each: max 5.7e-5 at c = 0.02,
// 1.4e-5 at 0.01, 5.1e-6 at 0.005, 1.4e-6 at 0.0025, 2.8e-7 at 0.00125).
// So the 1e-6 bound is checked at c = 1e-3, the default c = 0.01 against 2e-5,
// and the order of convergence separately.
namespace {
double conservative_energy_error(double c, double ratio, double b, bool cohesion) {
  PairSetup s;
  s.r2 = ratio * r0;
  s.speed = 50.0;
  s.engine.c = c;
  s.engine.contact.cohesion = cohesion;
  s.engine.contact.k_out_over_k_in = 1.0;
  s.engine.contact.sliding = false;
  s.engine.contact.rolling = false;
  s.impact_parameter = b;
  const PairResult r = run_pair_collision(s);
  EXPECT_EQ(r.outcome, PairOutcome::bounced);
  EXPECT_GT(r.contacts_made, 0u);
  // roundoff: each of the 2 kicks per step rounds each velocity to its ulp
  EXPECT_LT(r.momentum_change, 4.0 * r.steps * 2.2e-16 * r.momentum_scale);
  return std::abs(r.energy_final - r.energy_initial) / std::abs(r.energy_initial);
}
}  // namespace

TEST(TwoSphere, EnergyConservedThroughCollisionWithoutDissipation) {
  for (double ratio : {1.0, 0.6})
    for (double b : {0.0, 0.3 * r0, 0.9 * r0}) {
      EXPECT_LT(conservative_energy_error(1e-3, ratio, b, true), 1e-6) << ratio << " " << b;
      EXPECT_LT(conservative_energy_error(0.01, ratio, b, true), 2e-5) << ratio << " " << b;
    }
}

namespace {
// Two r0 spheres at 50 cm/s relative speed, the second starting a surface gap
// r0 away along its line of flight with impact parameter b, run for 4 r0 / v
// with the diagnostics taken at every step: over the steps in contact, the
// largest |total - total at the start| and the peak elastic and spring energies.
struct ContactEnergies {
  double e0 = 0.0, kinetic0 = 0.0, worst = 0.0, elastic_peak = 0.0, spring_peak = 0.0;
  std::uint64_t steps_in_contact = 0;
};
ContactEnergies energies_through_contact(const EngineConfig& cfg, double b) {
  SphereStore s;
  s.add({0, 0, 0}, r0, rho);
  s.add({-std::sqrt(9.0 * r0 * r0 - b * b), b, 0}, r0, rho);
  const double v = 50.0;
  s.vel[0] = {-v / 2, 0, 0};
  s.vel[1] = {v / 2, 0, 0};
  Engine e(s, resolve(cfg, s, v));
  ContactEnergies c;
  c.e0 = e.diagnostics().total();
  c.kinetic0 = e.diagnostics().kinetic();
  e.run(static_cast<std::uint64_t>(4.0 * r0 / v / e.settings().dt), 1, [&](const Engine& en) {
    const Diagnostics d = en.diagnostics();
    if (d.contacts > 0) {
      ++c.steps_in_contact;
      c.worst = std::max(c.worst, std::abs(d.total() - c.e0));
      c.elastic_peak = std::max(c.elastic_peak, d.potential_elastic);
      c.spring_peak = std::max(c.spring_peak, d.potential_spring);
    }
    return false;
  });
  return c;
}
}  // namespace

// The same conservative pair, head on, with the total energy of the
// diagnostics (kinetic + vdW + elastic k delta^2 / 4) taken at every step, also
// at the deepest overlap, where the elastic term holds nearly all of it: an
// elastic energy off by any factor (k delta^2 / 2, say) or a vdW potential that
// does not continue F(h_min) inside the contact would break the bound there.
TEST(TwoSphere, TotalEnergyHoldsAtEveryStepInsideTheContact) {
  EngineConfig cfg;
  cfg.exact_pairs = true;
  cfg.contact.k_out_over_k_in = 1.0;
  cfg.contact.sliding = false;
  cfg.contact.rolling = false;
  const ContactEnergies c = energies_through_contact(cfg, 0.0);
  ASSERT_GT(c.steps_in_contact, 100u) << "the pair never stayed in contact";
  EXPECT_GT(c.elastic_peak, 0.9 * c.kinetic0) << "the contact never stored the collision's energy";
  // the one-off error of the force's kink at contact onset, at c = 0.01 (above)
  EXPECT_LT(c.worst, 2e-5 * std::abs(c.e0));
}

// The spring sliding law without dissipation (k_out = k_in: no tangential
// damping; mu_s so large that the spring never slides): an oblique collision
// stores part of its energy in the tangential spring, k_t |xi|^2 / 2, and the
// total with it must hold at every step in contact as well (measured: within
// 1.4e-3 of the spring's peak energy, 2.5e-5 of the total, at c = 0.01).
TEST(TwoSphere, SpringLawEnergyHoldsAtEveryStepOfAnObliqueContact) {
  EngineConfig cfg;
  cfg.exact_pairs = true;
  cfg.contact.k_out_over_k_in = 1.0;
  cfg.contact.sliding_law = SlidingLaw::spring;
  cfg.contact.mu_s = 1e6;
  cfg.contact.rolling = false;
  const ContactEnergies c = energies_through_contact(cfg, 0.5 * r0);
  ASSERT_GT(c.steps_in_contact, 100u) << "the pair never stayed in contact";
  EXPECT_GT(c.spring_peak, 0.01 * std::abs(c.e0)) << "the tangential spring never held energy";
  EXPECT_LT(c.worst, 0.02 * c.spring_peak) << "worst " << c.worst << " spring peak " << c.spring_peak;
  EXPECT_LT(c.worst, 1e-4 * std::abs(c.e0)) << "worst " << c.worst << " e0 " << c.e0;
}

TEST(TwoSphere, EnergyErrorIsSecondOrderInTimeStep) {
  double coarse = 0.0, fine = 0.0;
  for (double b = 0.0; b < 1.5 * r0; b += 0.1 * r0) {
    coarse += conservative_energy_error(0.004, 1.0, b, false);
    fine += conservative_energy_error(0.001, 1.0, b, false);
  }
  // second order: a factor 16 for c / 4; first order would give 4
  EXPECT_GT(coarse / fine, 9.0);
}

// Two 0.1 um monomers at a 1000 K thermal speed stick and come to rest where
// the hysteretic spring can balance cohesion: 2 F_vdw(h_min)/k_in <= delta <= 2 F_vdw(h_min)/k_out.
TEST(TwoSphere, ThermalMonomersStickInsideTheHysteresisBand) {
  for (double b : {0.0, 0.5 * r0}) {
    PairSetup s;
    s.speed = 6.1;  // mean thermal relative speed scale at 1000 K
    s.impact_parameter = b;
    const PairResult r = run_pair_collision(s);
    ASSERT_EQ(r.outcome, PairOutcome::stuck) << "b " << b;
    const double f = vdw::force(s.engine.contact.h_min, r0, r0, s.engine.contact.hamaker);
    const double lo = 2 * f / r.k_in, hi = 2 * f / (s.engine.contact.k_out_over_k_in * r.k_in);
    EXPECT_GE(r.final_overlap, lo * (1 - 1e-6)) << "b " << b;
    EXPECT_LE(r.final_overlap, hi * (1 + 1e-6)) << "b " << b;
    EXPECT_LT(r.momentum_change, 4.0 * r.steps * 2.2e-16 * r.momentum_scale);
  }
}

// Sliding friction at a static contact: a sphere spinning about an axis normal
// to the contact normal has its contact point sliding; the friction force
// mu_s F_el decelerates the relative tangential velocity at
//   d|v_t|/dt = -mu_s F_el (1/m_i + 1/m_j + a_i^2/I_i + a_j^2/I_j),
// a_k the lever arms d r_k/(r_i + r_j). The pair sits at the cohesive
// equilibrium with k_in = k_out, so F_el = F_vdw(h_min) is constant.
TEST(TwoSphere, SlidingFrictionDeceleratesAtThePredictedRate) {
  const double ri = r0, rj = 0.6 * r0;
  ContactParams p;
  p.k_in = 1.0e3;
  p.k_out_over_k_in = 1.0;
  p.rolling = false;
  const double f_vdw = vdw::force(p.h_min, ri, rj, p.hamaker);
  const double delta = 2 * f_vdw / p.k_in;  // F_el = F_vdw
  const double d = ri + rj - delta;
  SphereStore s;
  s.add({0, 0, 0}, ri, rho);
  s.add({d, 0, 0}, rj, rho);
  const double w0 = 1e4;  // [rad/s] about z: contact point of i moves at w0 a_i along +y
  s.omega[0] = {0, 0, w0};
  EngineSettings es;
  es.contact = p;
  es.exact_pairs = true;
  es.dt = reference_time_step(0.01, p, 0.1, rj, ri, sphere_mass(rj, rho));
  Engine e(s, es);
  auto vt = [&] {
    const double ai = d * ri / (ri + rj), aj = d * rj / (ri + rj);
    // j's contact point relative to i's, y component
    return (s.vel[1].y - s.vel[0].y) - s.omega[0].z * ai - s.omega[1].z * aj;
  };
  const double ai = d * ri / (ri + rj), aj = d * rj / (ri + rj);
  const double rate = p.mu_s * f_vdw *
                      (1 / s.mass[0] + 1 / s.mass[1] + ai * ai / s.inertia[0] + aj * aj / s.inertia[1]);
  const double v0 = vt();
  ASSERT_LT(v0, 0.0);
  const double t_stop = std::abs(v0) / rate;
  const auto n = static_cast<std::uint64_t>(0.3 * t_stop / es.dt);
  e.run(n);
  const double measured = (vt() - v0) / e.time();  // > 0: |v_t| shrinks
  EXPECT_NEAR(measured / rate, 1.0, 0.01);
  // and it keeps decelerating until the contact point no longer slides
  e.run(static_cast<std::uint64_t>(1.0 * t_stop / es.dt));
  EXPECT_LT(std::abs(vt()), 0.01 * std::abs(v0));
}

TEST(TwoSphere, BadSetupNamesTheKey) {
  auto key_of = [](const PairSetup& s) { return test::config_error_key([&] { run_pair_collision(s); }); };
  PairSetup s;
  s.r2 = -1e-5;
  EXPECT_EQ(key_of(s), "r2");
  s = PairSetup{};
  s.speed = std::nan("");
  EXPECT_EQ(key_of(s), "speed");
  s = PairSetup{};
  s.engine.contact.k_out_over_k_in = 2.0;
  EXPECT_EQ(key_of(s), "contact.k_out_over_k_in");
  s = PairSetup{};
  s.impact_parameter = 3e-5;
  EXPECT_EQ(key_of(s), "impact_parameter");
}
