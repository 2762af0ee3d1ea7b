// Creating bodies from spheres (welding) and writing the members back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/rng.hpp"
#include "rigid/body_store.hpp"
#include "rigid/rigid_integrator.hpp"
#include "rigid_fixtures.hpp"

using namespace dustagg;
using namespace dustagg::rigid;
using namespace rigid_test;

namespace {
double max_abs_component(const Vec3& a) { return std::max({std::abs(a.x), std::abs(a.y), std::abs(a.z)}); }

// Momentum and angular momentum (orbital + spin) of spheres [0, n) about a point.
struct Momenta {
  Vec3 p, l;
};
Momenta momenta_of_first(const SphereStore& s, std::size_t n, const Vec3& about) {
  Momenta m;
  for (std::size_t i = 0; i < n; ++i) {
    m.p += s.mass[i] * s.vel[i];
    m.l += s.mass[i] * cross(s.pos[i] - about, s.vel[i]) + s.inertia[i] * s.omega[i];
  }
  return m;
}
}  // namespace

// Welding keeps the spheres' total momentum and angular momentum (about any
// point, spins included): V = P/M, omega = I^-1 L_com. The internal motion is
// dropped, so the kinetic energy can only fall. Afterwards the members move
// rigidly and the SphereStore's momenta equal the body's.
TEST(BodyStore, WeldingConservesMomentumAndAngularMomentum) {
  SphereStore s = store_of(asymmetric_body({2e-4, 1e-4, -1e-4}));
  s.add({1e-3, 0, 0}, r0, density, {5, 6, 7}, {1, 2, 3});  // a free sphere, not welded
  Rng rng({4, 2});
  double ke0 = 0.0;
  for (std::size_t i = 0; i < 5; ++i) {
    s.vel[i] = Vec3{rng.normal(), rng.normal(), rng.normal()} * 10.0;     // [cm/s]
    s.omega[i] = Vec3{rng.normal(), rng.normal(), rng.normal()} * 1e6;    // [rad/s]
    ke0 += 0.5 * s.mass[i] * norm2(s.vel[i]) + 0.5 * s.inertia[i] * norm2(s.omega[i]);
  }
  const Vec3 about{-3e-4, 2e-4, 5e-4};
  const Momenta m0 = momenta_of_first(s, 5, about);
  const Vec3 p0 = m0.p, l0 = m0.l;
  const SphereStore before = s;

  BodyStore b;
  const std::int32_t j = b.add_range(s, 0, 5);
  EXPECT_EQ(j, 0);
  ASSERT_EQ(b.size(), 1u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(s.body[i], 0);
  EXPECT_EQ(s.body[5], -1);
  EXPECT_EQ(s.pos[5], before.pos[5]);
  EXPECT_EQ(s.vel[5], before.vel[5]);
  EXPECT_EQ(s.omega[5], before.omega[5]);

  EXPECT_LT(norm(momentum(b) - p0), 1e-14 * norm(p0));
  EXPECT_LT(norm(angular_momentum(b, about) - l0), 1e-13 * norm(l0));
  EXPECT_LT(kinetic_energy(b), ke0);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_LT(norm(s.pos[i] - before.pos[i]), 1e-15 * norm(before.pos[i]));

  const Momenta m1 = momenta_of_first(s, 5, about);
  EXPECT_LT(norm(m1.p - p0), 1e-14 * norm(p0));
  EXPECT_LT(norm(m1.l - l0), 1e-13 * norm(l0));
}

// update_members writes x_i = x_j + r_ij, v_i = v_j + w x r_ij, w_i = w,
// r_ij = rotate(q, offset): checked against an independent evaluation with the
// rotation matrix, for a body given a new orientation, position and motion.
TEST(BodyStore, MembersFollowTheBody) {
  SphereStore s = store_of(triangle({1e-4, 0, 0}));
  s.add({5e-4, 0, 0}, r0, density, {1, 1, 1});  // free
  BodyStore b;
  b.add_range(s, 0, 3);
  b.q[0] = normalised(Quat{0.2, {0.4, -0.1, 0.9}});
  b.pos[0] = {-1e-4, 3e-4, 2e-4};
  const Vec3 w{3e5, -1e5, 2e5};
  b.set_velocity(0, {10, -20, 30}, w);
  EXPECT_LT(norm(b.omega_inertial(0) - w), 1e-15 * norm(w));
  const SphereStore before = s;
  update_members(b, s, History::save);
  const Mat3 r = to_matrix(b.q[0]);
  for (std::size_t k = 0; k < 3; ++k) {
    const Vec3 rij = r * b.offset_b[k];
    EXPECT_LT(norm(s.pos[k] - (b.pos[0] + rij)), 1e-15 * norm(b.pos[0]));
    EXPECT_LT(max_abs_component(s.vel[k] - (b.vel[0] + cross(w, rij))), 1e-14 * norm(b.vel[0]));
    EXPECT_LT(norm(s.omega[k] - w), 1e-15 * norm(w));
    EXPECT_EQ(s.pos_prev[k], before.pos[k]) << "History::save keeps the previous positions";
  }
  EXPECT_EQ(s.pos[3], before.pos[3]);
  EXPECT_EQ(s.vel[3], before.vel[3]);
  EXPECT_EQ(s.pos_prev[3], before.pos_prev[3]);
}

TEST(BodyStore, SeveralBodiesAndErrors) {
  SphereStore s = store_of(asymmetric_body());
  const auto tri = triangle({1e-3, 0, 0});
  for (const auto& p : tri) s.add(p.x, p.r, density);
  BodyStore b;
  const std::vector<std::size_t> second{7, 5, 6};
  EXPECT_EQ(b.add_range(s, 0, 5), 0);
  EXPECT_EQ(b.add(s, second), 1);
  EXPECT_EQ(b.members(1).size(), 3u);
  EXPECT_EQ(b.members(1)[0], 7u);
  EXPECT_EQ(s.body[6], 1);
  const std::vector<std::size_t> taken{4}, out{99}, twice{};
  EXPECT_THROW(b.add(s, taken), std::invalid_argument);
  EXPECT_THROW(b.add(s, out), std::invalid_argument);
  EXPECT_THROW(b.add(s, twice), std::invalid_argument);
  s.add({0, 1e-3, 0}, r0, density);
  const std::vector<std::size_t> dup{8, 8};
  EXPECT_THROW(b.add(s, dup), std::invalid_argument);
  EXPECT_EQ(s.body[8], -1) << "a failed add leaves the spheres free";
  EXPECT_EQ(b.size(), 2u);
}
