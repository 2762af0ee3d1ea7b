// Member spheres never move relative to each other, however the body is
// pushed and spun; free spheres are left alone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/rng.hpp"
#include "rigid/body_store.hpp"
#include "rigid/rigid_integrator.hpp"
#include "rigid_fixtures.hpp"

using namespace dustagg;
using namespace dustagg::rigid;
using namespace rigid_test;

// Two bodies (the asymmetric chain and a triangle) and a free sphere. Every
// member gets a fixed random force (inertial, so the torque changes as the body
// turns) plus fresh random noise each step, and a random spin torque. The
// bodies spin up to dt|w| > 1e-4 and translate; the member-member distances
// (computed from the sphere store) must stay at their initial values to
// roundoff, and |q| = 1.
TEST(Rigidity, MemberDistancesNeverChange) {
  SphereStore s = store_of(asymmetric_body({1e-4, -2e-4, 5e-5}));
  for (const auto& p : triangle({-3e-4, 1e-4, 0})) s.add(p.x, p.r, density);
  const std::size_t free_sphere = s.add({5e-3, 5e-3, 5e-3}, r0, density, {1, 2, 3}, {4, 5, 6});
  BodyStore b;
  b.add_range(s, 0, 5);
  b.add_range(s, 5, 3);
  const double f_scale = 2e-6;  // [dyn]
  Rng rng({7, 1});
  std::vector<Vec3> fixed(s.size());
  for (auto& f : fixed) f = Vec3{rng.normal(), rng.normal(), rng.normal()} * f_scale;
  auto push = [&](SphereStore& st) {
    for (std::size_t i = 0; i < st.size(); ++i) {
      st.force[i] = fixed[i] + Vec3{rng.normal(), rng.normal(), rng.normal()} * (0.3 * f_scale);
      st.torque[i] = Vec3{rng.normal(), rng.normal(), rng.normal()} * (0.3 * f_scale * r0);
    }
  };
  auto distances = [&] {
    std::vector<double> d;
    for (std::size_t j = 0; j < b.size(); ++j)
      for (std::uint32_t a : b.members(j))
        for (std::uint32_t c : b.members(j))
          if (a < c) d.push_back(norm(s.pos[a] - s.pos[c]));
    return d;
  };
  const std::vector<double> d0 = distances();
  ASSERT_EQ(d0.size(), 10u + 3u);
  const SphereStore before = s;
  push(s);
  reduce_forces(b, s);
  const double dt = 1e-10;
  double worst = 0.0, worst_q = 0.0;
  for (int k = 1; k <= 20000; ++k) {
    step(b, s, dt, push);
    if (k % 50 == 0) {
      const auto d = distances();
      for (std::size_t p = 0; p < d.size(); ++p) worst = std::max(worst, std::abs(d[p] - d0[p]) / d0[p]);
      for (const Quat& q : b.q) worst_q = std::max(worst_q, std::abs(q.w * q.w + norm2(q.v) - 1.0));
    }
  }
  double dtw = 0.0;
  for (std::size_t j = 0; j < b.size(); ++j) dtw = std::max(dtw, dt * norm(b.omega_b[j]));
  std::printf("rigidity: max dt|w| reached %.1e, max relative distance change %.1e, max ||q|^2 - 1| %.1e, "
              "body 0 moved %.1e cm\n",
              dtw, worst, worst_q, norm(b.pos[0] - before.pos[0]));
  EXPECT_GT(dtw, 1e-4) << "the bodies did spin up";
  EXPECT_GT(rotation_angle_between(Quat{}, b.q[0]), 0.1);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_q, 1e-15);
  // The free sphere: neither moved nor re-labelled (the engine moves it).
  EXPECT_EQ(s.pos[free_sphere], before.pos[free_sphere]);
  EXPECT_EQ(s.vel[free_sphere], before.vel[free_sphere]);
  EXPECT_EQ(s.omega[free_sphere], before.omega[free_sphere]);
  EXPECT_EQ(s.body[free_sphere], -1);
}
