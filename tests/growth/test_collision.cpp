// One growth step by a simulated collision (SPEC section 5, growth/collision.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "growth/aim.hpp"
#include "growth/ballistic_sticking.hpp"
#include "growth/collision.hpp"
#include "growth/connectivity.hpp"
#include "growth/thermal_speed.hpp"
#include "growth_test_support.hpp"

namespace dustagg {
namespace {

using growth_test::min_distance_ratio;

constexpr double r0 = 1e-5;

SphereStore single_monomer(double r = r0) {
  SphereStore s;
  s.add({}, r, 2.25);
  return s;
}

Projectile monomer(double r = r0) {
  MonomerRadii radii;
  radii.kind = MonomerRadii::Kind::constant;
  radii.r0 = r;
  Rng rng({1});
  return monomer_projectile(radii, rng);
}

// Derivation: two graphite monomers at 1000 K meet at ~6 cm/s, far below the
// sticking speed (~1 m/s at this size, SPEC section 2), so they must stick; the
// settle criterion must then stop the run long before the 5e-4 s cap (the
// reference code shows every distance final within ~1e-5 s of contact).
TEST(Collision, MonomerMonomerAt1000KSticksAndSettles) {
  SphereStore agg = single_monomer();
  const EngineConfig engine;
  const CollisionSettings settings;  // T = 1000 K, settle criterion
  const CollisionRecord rec = collide(agg, monomer(), engine, settings, /*seed=*/42, /*index=*/1);

  ASSERT_EQ(agg.size(), 2u);
  EXPECT_EQ(connected_components(agg, 1.01), 1u);
  EXPECT_TRUE(rec.settled) << "ran to max_time";
  EXPECT_GT(rec.simulated_time, 0.0);
  EXPECT_LT(rec.simulated_time, 5e-5) << "settling took " << rec.simulated_time << " s";
  EXPECT_EQ(rec.retries, 0u);
  EXPECT_EQ(rec.misses, 0u) << "a monomer cannot miss a monomer target (R_t = 0, offset 0)";
  EXPECT_EQ(rec.contacts, 1u);
  EXPECT_EQ(rec.index, 1u);
  EXPECT_GT(rec.steps, 0u);
  EXPECT_NEAR(rec.simulated_time, static_cast<double>(rec.steps) * rec.dt, 1e-9 * rec.simulated_time);
  // in contact: slight overlap, no deep interpenetration
  const double ratio = min_distance_ratio(agg);
  EXPECT_LT(ratio, 1.0);
  EXPECT_GT(ratio, 0.9);
  // re-centred (positions only)
  EXPECT_LT(norm(agg.centre_of_mass()), 1e-12 * r0);
  // both started at rest: velocities were added in the zero-momentum frame, so
  // the total momentum stays ~0 (compared with the momentum mu v each carried).
  const double m = sphere_mass(r0, 2.25);
  EXPECT_LT(norm(agg.momentum()), 1e-9 * 0.5 * m * rec.speed);
  // the speed is the Maxwell draw of stream (seed, collision, attempt 0) for the projectile's mass
  Rng rng({42, 1, 0});
  EXPECT_EQ(rec.speed, maxwell_speed(rng, 1000.0, m));
}

// The same collision in fixed mode runs exactly max_time and is not "settled";
// it must end in the same bound pair.
TEST(Collision, FixedDurationRunsToMaxTime) {
  SphereStore agg = single_monomer();
  CollisionSettings settings;
  settings.fixed_duration = true;
  settings.max_time = 2e-5;  // a shortened "fixed" run, enough for the pair to bind
  const CollisionRecord rec = collide(agg, monomer(), EngineConfig{}, settings, 42, 1);
  ASSERT_EQ(agg.size(), 2u);
  EXPECT_FALSE(rec.settled);
  EXPECT_GE(rec.simulated_time, settings.max_time * (1 - 1e-12));
  EXPECT_LT(rec.simulated_time, settings.max_time + 2 * rec.dt);
  EXPECT_EQ(connected_components(agg), 1u);
}

// Without cohesion two monomers bounce (restitution 0.63); the result is never
// connected, so every attempt fails and after max_retries + 1 attempts a
// RuntimeFailure names the limit, the caller's aggregate left as it was.
TEST(Collision, BouncesAreRetriedThenAClearError) {
  SphereStore agg = single_monomer();
  agg.vel[0] = {1, -2, 3};
  agg.omega[0] = {4, 5, -6};
  const SphereStore before = agg;
  EngineConfig engine;
  engine.contact.cohesion = false;
  CollisionSettings settings;
  settings.fixed_duration = true;
  settings.max_time = 1e-5;  // contact after ~g0/v = 1.6e-6 s, then they fly apart
  settings.max_retries = 2;
  std::vector<std::uint32_t> attempts;  // each attempt, once
  const CollisionProgress progress = [&](const CollisionCheck& c) {
    if (attempts.empty() || attempts.back() != c.attempt) attempts.push_back(c.attempt);
  };
  try {
    collide(agg, monomer(), engine, settings, 5, 1, progress);
    FAIL() << "a bounce was accepted as a connected aggregate";
  } catch (const RuntimeFailure& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("collision.max_retries"), std::string::npos) << msg;
    EXPECT_NE(msg.find("3 attempts"), std::string::npos) << msg;
  }
  EXPECT_EQ(attempts, (std::vector<std::uint32_t>{0, 1, 2}));
  ASSERT_EQ(agg.size(), 1u) << "the failed collision left its projectile in the aggregate";
  EXPECT_EQ(agg.pos[0], before.pos[0]);
  EXPECT_EQ(agg.vel[0], before.vel[0]);
  EXPECT_EQ(agg.omega[0], before.omega[0]);
}

// A straight chain of touching monomers is a sparse target: the square
// +-R_t covers far more than its shadow, so aims miss and must be redrawn.
// The record must count the misses of all attempts, and the aggregate must
// still be hit and joined. Replaying the stream (seed, k, 0) with our own
// line-sphere test gives the exact number of misses and the offset (these
// collisions stick at the first attempt; each attempt's misses add to the
// record, collision.cpp).
TEST(Collision, MissesOnASparseTargetAreRedrawnAndCounted) {
  SphereStore chain;
  const int n = 6;
  for (int i = 0; i < n; ++i) chain.add({(i - 0.5 * (n - 1)) * 2 * r0 * (1 - 1e-6), 0, 0}, r0, 2.25);
  ASSERT_EQ(connected_components(chain), 1u);
  const double r_t = target_radius(chain);
  EXPECT_NEAR(r_t, 5 * r0 * (1 - 1e-6), 1e-12 * r0);

  std::uint32_t total_misses = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    // replay the aim: a miss is a line whose distance to every centre is >= r_p + r_i
    Rng rng({seed, 1, 0});
    const double m_p = sphere_mass(r0, 2.25);
    (void)maxwell_speed(rng, 1000.0, m_p);
    std::uint32_t expected_misses = 0;
    double expected_offset = 0;
    for (;;) {
      const Aim aim = random_aim(rng, r_t);
      bool hit = false;
      for (const auto& x : chain.pos) {
        const Vec3 w = x - (chain.centre_of_mass() + aim.offset);
        const Vec3 perp = w - dot(w, aim.direction) * aim.direction;
        if (norm(perp) < 2 * r0) hit = true;
      }
      if (hit) {
        expected_offset = norm(aim.offset);
        break;
      }
      ++expected_misses;
    }
    SphereStore agg = chain;
    CollisionSettings settings;
    settings.max_time = 5e-5;  // only the aim matters here; keep the run short
    const CollisionRecord rec = collide(agg, monomer(), EngineConfig{}, settings, seed, 1);
    EXPECT_EQ(agg.size(), static_cast<std::size_t>(n + 1));
    EXPECT_EQ(connected_components(agg), 1u);
    EXPECT_EQ(rec.target_radius, r_t);
    ASSERT_EQ(rec.retries, 0u) << "seed " << seed << ": the replay covers the first attempt only";
    EXPECT_EQ(rec.misses, expected_misses) << "seed " << seed;
    EXPECT_DOUBLE_EQ(rec.offset, expected_offset) << "seed " << seed;
    EXPECT_LE(rec.offset, std::sqrt(2.0) * r_t);
    total_misses += rec.misses;
  }
  EXPECT_GT(total_misses, 0u) << "no aim ever missed a sparse chain: misses are not drawn or not counted";
}

TEST(Collision, InvalidSettingsNameTheKey) {
  SphereStore agg = single_monomer();
  CollisionSettings s;
  s.temperature = -1.0;
  try {
    collide(agg, monomer(), EngineConfig{}, s, 1, 1);
    FAIL() << "negative temperature accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "growth.T");
  }
  EXPECT_EQ(agg.size(), 1u);
}

}  // namespace
}  // namespace dustagg
