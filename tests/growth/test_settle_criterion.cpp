// The settle criterion as a state machine: calm needs the same contact set and
// internal KE below the threshold; settled needs window_steps of calm without
// a break.
#include <gtest/gtest.h>

#include "growth/settle_criterion.hpp"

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
  SettleCriterion s(1e-6, 1000, 7);
  EXPECT_FALSE(s.observe(check(200, 0.5e-6)));
  EXPECT_FALSE(s.observe(check(400, 0.5e-6)));
  EXPECT_FALSE(s.observe(check(800, 0.5e-6)));
  EXPECT_TRUE(s.observe(check(1000, 0.5e-6)));  // calm since step 0
  EXPECT_TRUE(s.settled());
  EXPECT_TRUE(s.observe(check(1200, 1.0)));  // stays settled
}

TEST(SettleCriterion, EnergyAboveThresholdRestartsTheWindow) {
  SettleCriterion s(1e-6, 1000, 7);
  EXPECT_FALSE(s.observe(check(200, 0.5e-6)));
  EXPECT_FALSE(s.observe(check(400, 2e-6)));  // not calm: window restarts at 400
  EXPECT_FALSE(s.observe(check(1200, 0.5e-6)));
  EXPECT_TRUE(s.observe(check(1400, 0.5e-6)));
  EXPECT_DOUBLE_EQ(s.energy_ratio(check(0, 3e-6)), 3.0);
}

TEST(SettleCriterion, AContactChangeRestartsTheWindow) {
  SettleCriterion s(1e-6, 1000, 7);
  EXPECT_FALSE(s.observe(check(600, 0.0, 8)));  // contact made
  EXPECT_FALSE(s.observe(check(1400, 0.0, 8)));
  EXPECT_TRUE(s.observe(check(1600, 0.0, 8)));
}

TEST(SettleCriterion, AStricterEnergyDoesNotSettleWhereTheDefaultDoes) {
  SettleCriterion loose(1e-6, 400, 7), strict(1e-8, 400, 7);
  for (std::uint64_t k = 1; k <= 4; ++k) {
    loose.observe(check(200 * k, 1e-7));
    strict.observe(check(200 * k, 1e-7));
  }
  EXPECT_TRUE(loose.settled());
  EXPECT_FALSE(strict.settled());
}

TEST(SettleCriterion, WindowStepsRoundUp) {
  EXPECT_EQ(SettleCriterion::window_steps(2e-6, 1e-11), 200000u);
  EXPECT_EQ(SettleCriterion::window_steps(2.5e-11, 1e-11), 3u);
}

}  // namespace
}  // namespace dustagg
