// Many-sphere conservation laws and the consistency of the energy diagnostics
// with the applied forces.
#include <gtest/gtest.h>

#include <cmath>

#include "diagnostics/energy.hpp"
#include "experiments/test_aggregates.hpp"
#include "integrator/engine.hpp"
#include "integrator/engine_config.hpp"
#include "neighbour/all_pairs.hpp"

using namespace dustagg;

namespace {
// A small aggregate of equal spheres whose members all move: contacts load,
// unload, slide and roll.
SphereStore stirred_aggregate(std::size_t n, double speed) {
  MonomerRadii equal;
  equal.kind = MonomerRadii::Kind::constant;
  SphereStore s = porous_ballistic_aggregate(n, equal, 2.25, 9);
  Rng rng({21});
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.vel[i] = {rng.normal() * speed, rng.normal() * speed, rng.normal() * speed};
    s.omega[i] = Vec3{rng.normal(), rng.normal(), rng.normal()} * (speed / s.radius[i]);
  }
  return s;
}
}  // namespace

// Every interaction acts equal and opposite at one point (sliding), or is
// central (elastic, vdW), or has opposite torques for equal radii (rolling):
// linear and angular momentum are conserved to roundoff.
TEST(Conservation, MomentumAndAngularMomentumWithAllForces) {
  SphereStore s = stirred_aggregate(40, 2.0);
  const Vec3 p0 = s.momentum();
  const Vec3 l0 = s.angular_momentum({});
  double p_scale = 0.0, l_scale = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    p_scale += s.mass[i] * norm(s.vel[i]);
    l_scale += s.mass[i] * norm(cross(s.pos[i], s.vel[i])) + s.inertia[i] * norm(s.omega[i]);
  }
  // every pair every step (no far-force hold, which is checked below)
  EngineConfig exact_far;
  exact_far.far_gap = exact_far.cutoff_gap;
  SphereStore held = s;
  Engine e(s, resolve(exact_far, s, 6.1));
  const std::uint64_t steps = 20000;
  e.run(steps);
  EXPECT_GT(e.contacts(), 0u);
  EXPECT_LT(norm(s.momentum() - p0), 4.0 * steps * 2.2e-16 * p_scale);
  EXPECT_LT(norm(s.angular_momentum({}) - l0), 4.0 * steps * 2.2e-16 * l_scale);
  // With the default far-force hold the far forces are stale by up to
  // far_refresh of motion: still equal and opposite (momentum to roundoff), but
  // no longer exactly central, so angular momentum drifts by a tiny amount
  // (measured 1.1e-8 of the scale over these 2e4 steps).
  Engine h(held, resolve(EngineConfig{}, held, 6.1));
  h.run(steps);
  EXPECT_GT(h.far_refreshes(), 1u);
  EXPECT_LT(norm(held.momentum() - p0), 4.0 * steps * 2.2e-16 * p_scale);
  EXPECT_LT(norm(held.angular_momentum({}) - l0), 1e-7 * l_scale);
}

// The diagnostics' potential is the one whose gradient the engine applies:
// moving one sphere by a small dx changes U by -F.dx.
TEST(Conservation, PotentialIsConsistentWithForces) {
  MonomerRadii radii;  // lognormal
  SphereStore s = porous_ballistic_aggregate(30, radii, 2.25, 4);
  // open all contacts slightly so the potential is smooth (vdW only)
  const Vec3 c = s.centre_of_mass();
  for (auto& x : s.pos) x = c + (x - c) * 1.02;
  s.pos_prev = s.pos;
  ContactParams p;
  AllPairs all;
  all.update(s);
  compute_pair_forces(s, p, no_cutoff, all);
  const std::vector<Vec3> f = s.force;
  for (std::size_t i : {0u, 7u, 29u}) {
    for (int axis = 0; axis < 3; ++axis) {
      const double h = 1e-4 * s.radius[i];
      SphereStore plus = s, minus = s;
      plus.pos[i][axis] += h;
      minus.pos[i][axis] -= h;
      const double up = measure(plus, p, no_cutoff, all).potential();
      const double um = measure(minus, p, no_cutoff, all).potential();
      const double grad = (up - um) / (2 * h);
      EXPECT_NEAR(-grad, f[i][axis], 1e-5 * norm(f[i]) + 1e-20) << "sphere " << i << " axis " << axis;
    }
  }
}

// Kinetic energy bookkeeping: translational 1/2 m v^2 plus rotational 1/2 I w^2.
TEST(Conservation, KineticEnergyBookkeeping) {
  SphereStore s;
  s.add({0, 0, 0}, 1e-5, 2.25, {1, 2, 3}, {10, 0, 0});
  s.add({1e-3, 0, 0}, 2e-5, 2.25, {0, -1, 0}, {0, 0, 5});
  AllPairs all;
  all.update(s);
  const Diagnostics d = measure(s, ContactParams{}, no_cutoff, all);
  // solid spheres of density 2.25: m = 4/3 pi rho r^3, I = 2/5 m r^2
  const double pi = 3.14159265358979323846;
  const double m0 = 4.0 / 3.0 * pi * 2.25 * 1e-15, m1 = 4.0 / 3.0 * pi * 2.25 * 8e-15;
  const double i0 = 0.4 * m0 * 1e-10, i1 = 0.4 * m1 * 4e-10;
  EXPECT_NEAR(d.kinetic_translational, 0.5 * m0 * 14 + 0.5 * m1 * 1, 1e-14 * (m0 * 14 + m1));
  EXPECT_NEAR(d.kinetic_rotational, 0.5 * i0 * 100 + 0.5 * i1 * 25, 1e-14 * (i0 * 100 + i1 * 25));
  EXPECT_EQ(d.contacts, 0u);
  EXPECT_LT(d.potential_vdw, 0.0);
}
