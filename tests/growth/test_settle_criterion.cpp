// The settle criterion as a state machine: calm needs the same contact set and
// internal KE below the threshold; settled needs window_steps of calm without
// a break.
#include <gtest/gtest.h>

#include "growth/settle_criterion.hpp"

#include <algorithm>

namespace dustagg {
namespace {

CollisionCheck check(std::uint64_t steps, double energy, std::uint64_t signature = 7) {
  CollisionCheck c;
  c.steps = steps;
  c.internal_energy = energy;
  c.energy_scale = 1.0;
  c.signature = signature;
  return c;
}

TEST(SettleCriterion, SettlesAfterAFullCalmWindow) {
  SettleCriterion s({1e-6, 1000.0}, 1.0, 100000, 7);
  EXPECT_FALSE(s.observe(check(200, 0.5e-6)));
  EXPECT_FALSE(s.observe(check(400, 0.5e-6)));
  EXPECT_FALSE(s.observe(check(800, 0.5e-6)));
  EXPECT_TRUE(s.observe(check(1000, 0.5e-6)));  // calm since step 0
  EXPECT_TRUE(s.settled());
  EXPECT_TRUE(s.observe(check(1200, 1.0)));  // stays settled
}

TEST(SettleCriterion, EnergyAboveThresholdRestartsTheWindow) {
  SettleCriterion s({1e-6, 1000.0}, 1.0, 100000, 7);
  EXPECT_FALSE(s.observe(check(200, 0.5e-6)));
  EXPECT_FALSE(s.observe(check(400, 2e-6)));  // not calm: window restarts at 400
  EXPECT_FALSE(s.observe(check(1200, 0.5e-6)));
  EXPECT_TRUE(s.observe(check(1400, 0.5e-6)));
  EXPECT_DOUBLE_EQ(s.energy_ratio(check(0, 3e-6)), 3.0);
}

TEST(SettleCriterion, AContactChangeRestartsTheWindow) {
  SettleCriterion s({1e-6, 1000.0}, 1.0, 100000, 7);
  EXPECT_FALSE(s.observe(check(600, 0.0, 8)));  // contact made
  EXPECT_FALSE(s.observe(check(1400, 0.0, 8)));
  EXPECT_TRUE(s.observe(check(1600, 0.0, 8)));
}

TEST(SettleCriterion, AStricterEnergyDoesNotSettleWhereTheDefaultDoes) {
  SettleCriterion loose({1e-6, 400.0}, 1.0, 100000, 7), strict({1e-8, 400.0}, 1.0, 100000, 7);
  for (std::uint64_t k = 1; k <= 4; ++k) {
    loose.observe(check(200 * k, 1e-7));
    strict.observe(check(200 * k, 1e-7));
  }
  EXPECT_TRUE(loose.settled());
  EXPECT_FALSE(strict.settled());
}

// Two unit spheres on the x axis at surface gap `gap` (one body each, or one rigid body).
SphereStore pair_at(double gap, std::int32_t body_a = -1, std::int32_t body_b = -1) {
  SphereStore s;
  s.add({0.0, 0.0, 0.0}, 1.0, 1.0, {}, {}, body_a);
  s.add({2.0 + gap, 0.0, 0.0}, 1.0, 1.0, {}, {}, body_b);
  return s;
}

// Feeds calm checks every 100 steps from `from` to `to` (inclusive) with the
// gap given by gap(steps); returns the step at which it settled (0: not).
template <class Gap>
std::uint64_t feed(SettleCriterion& c, std::uint64_t from, std::uint64_t to, Gap gap, std::int32_t body_b = -1) {
  for (std::uint64_t k = from; k <= to; k += 100) {
    const SphereStore s = pair_at(gap(k), body_b >= 0 ? body_b : -1, body_b);
    CollisionCheck ch = check(k, 0.0);
    ch.spheres = &s;
    if (c.observe(ch)) return k;
  }
  return 0;
}

TEST(SettleCriterion, NearContactCheckAddsAWindowWhenNothingCloses) {
  SettleCriterion c({1e-6, 1000.0, 0.01}, 1.0, 100000, 7);
  // calm window to 1000, gaps taken at 1000, compared at 2000
  EXPECT_EQ(feed(c, 100, 5000, [](std::uint64_t) { return 0.01; }), 2000u);
  EXPECT_EQ(c.near_restarts(), 0u);
}

TEST(SettleCriterion, DoesNotStopWhileANearContactIsClosing) {
  // closes 1e-6 per step from 0.015: it would touch at step 15000 < max 100000
  SettleCriterion c({1e-6, 1000.0, 0.01}, 1.0, 100000, 7);
  auto closing = [](std::uint64_t k) { return std::max(0.015 - 1e-6 * static_cast<double>(k), 1e-9); };
  EXPECT_EQ(feed(c, 100, 14000, closing), 0u);
  EXPECT_GE(c.near_restarts(), 10u);
  // once it has stopped closing (here: pinned at 1e-9), it settles two windows later
  SettleCriterion d({1e-6, 1000.0, 0.01}, 1.0, 100000, 7);
  auto stops = [](std::uint64_t k) { return k < 5000 ? 0.015 - 1e-6 * static_cast<double>(k) : 0.01; };
  const std::uint64_t at = feed(d, 100, 20000, stops);
  EXPECT_GE(at, 6000u);
  EXPECT_LE(at, 7000u);
}

TEST(SettleCriterion, SlowClosingThatCannotTouchBeforeMaxTimeDoesNotHoldTheStop) {
  // 1e-9 per step from 0.015: would need 1.5e7 steps, max is 1e5
  SettleCriterion c({1e-6, 1000.0, 0.01}, 1.0, 100000, 7);
  EXPECT_EQ(feed(c, 100, 5000, [](std::uint64_t k) { return 0.015 - 1e-9 * static_cast<double>(k); }), 2000u);
}

TEST(SettleCriterion, PairsOutsideTheBandOrInOneBodyAreIgnored) {
  auto closing = [](std::uint64_t k) { return 0.05 - 1e-6 * static_cast<double>(k); };  // gap > 0.01 (ri + rj) = 0.02
  SettleCriterion c({1e-6, 1000.0, 0.01}, 1.0, 100000, 7);
  EXPECT_EQ(feed(c, 100, 5000, closing), 2000u);
  SettleCriterion d({1e-6, 1000.0, 0.01}, 1.0, 100000, 7);
  auto near = [](std::uint64_t k) { return 0.015 - 1e-6 * static_cast<double>(k); };
  EXPECT_EQ(feed(d, 100, 5000, near, 3), 2000u);  // both spheres in rigid body 3
}

TEST(SettleCriterion, WithoutTheNearCheckTheClosingPairDoesNotMatter) {
  SettleCriterion c({1e-6, 1000.0, 0.0}, 1.0, 100000, 7);
  EXPECT_EQ(feed(c, 100, 5000, [](std::uint64_t k) { return 0.015 - 1e-6 * static_cast<double>(k); }), 1000u);
}

TEST(SettleCriterion, WindowStepsRoundUp) {
  EXPECT_EQ(SettleCriterion::window_steps(2e-6, 1e-11), 200000u);
  EXPECT_EQ(SettleCriterion::window_steps(2.5e-11, 1e-11), 3u);
}

}  // namespace
}  // namespace dustagg
