// The progress line's estimate of the wall time left (growth/progress_estimate.hpp).
#include <gtest/gtest.h>

#include <vector>

#include "growth/progress_estimate.hpp"

namespace dustagg {
namespace {

std::vector<CollisionRecord> records(const std::vector<std::uint64_t>& steps) {
  std::vector<CollisionRecord> r(steps.size());
  for (std::size_t k = 0; k < steps.size(); ++k) {
    r[k].index = static_cast<std::uint32_t>(k + 1);
    r[k].steps = steps[k];
  }
  return r;
}

TEST(ProgressEstimate, ConstantStepsGiveTheWorkLeftAtThisRunsPace) {
  // collisions 1-3 of C = 10 monomers, 1000 steps each, all in this run, at
  // 1e4 particle-steps/s: done 1000 (2 + 3 + 4) particle-steps in 0.9 s;
  // left collisions 4-9 with 5 ... 10 spheres: 1000 * 45 / 1e4 = 4.5 s
  const auto r = records({1000, 1000, 1000});
  EXPECT_NEAR(remaining_seconds(r, 0, 1, 10, 0.9), 4.5, 1e-12);
  // fragments of M = 5: five times the spheres, five times the work done
  // in the same time (a pace five times higher), so the same time left
  EXPECT_NEAR(remaining_seconds(r, 0, 5, 10, 0.9), 4.5, 1e-12);
}

TEST(ProgressEstimate, PaceIsThisRunsAndStepsAreTheLastWindowsOfTheWholeGrowth) {
  // collisions 1-4 came from a checkpoint (1000 steps each); this run did
  // collision 5 (spheres 6) with 31000 steps in 1.86 s: 1e5 particle-steps/s.
  // Window 5: mean steps (4 * 1000 + 31000) / 5 = 7000; left collisions 6-9,
  // spheres 7 ... 10 = 34: 7000 * 34 / 1e5 = 2.38 s
  const auto r = records({1000, 1000, 1000, 1000, 31000});
  EXPECT_NEAR(remaining_seconds(r, 4, 1, 10, 1.86, 5), 2.38, 1e-12);
  // the same pace from a run that went on with collision 5 after 11000 of
  // its steps: 20000 steps of 6 spheres in 1.2 s; the steps to come are the
  // whole collisions' (31000 for collision 5), so the same estimate
  EXPECT_NEAR(remaining_seconds(r, RunPart(4, 11000), 1, 10, 1.2, 5), 2.38, 1e-12);
  // window 1: this run's collision alone sets the steps, 31000 * 34 / 1e5
  EXPECT_NEAR(remaining_seconds(r, 4, 1, 10, 1.86, 1), 10.54, 1e-12);
  // a window longer than the growth takes every collision
  EXPECT_NEAR(remaining_seconds(r, 4, 1, 10, 1.86, 100), 2.38, 1e-12);
}

TEST(ProgressEstimate, NothingToGoOnOrNothingLeftIsZero) {
  const auto r = records({1000, 1000});
  EXPECT_EQ(remaining_seconds(r, 2, 1, 10, 5.0), 0.0);  // no collision in this run yet
  EXPECT_EQ(remaining_seconds(r, 0, 1, 10, 0.0), 0.0);  // no time measured
  EXPECT_EQ(remaining_seconds(r, 0, 1, 3, 1.0), 0.0);   // collisions 1 and 2 of C = 3: done
  EXPECT_EQ(remaining_seconds(records({0}), 0, 1, 10, 1.0), 0.0);  // no steps (cannot happen; no division by zero)
}

TEST(ProgressEstimate, AtTheCapEveryCollisionLeftRunsMaxTimeAtTheRecentTimeSteps) {
  // collisions 1-3 of C = 10 monomers, 1000 steps each in 0.9 s: 1e-4 s per
  // particle-step; time steps 4e-6, 2e-6, 1e-6 s
  auto r = records({1000, 1000, 1000});
  r[0].dt = 4e-6;
  r[1].dt = 2e-6;
  r[2].dt = 1e-6;
  // window 1: collisions 4-9 (45 spheres in motion) each 5e-3 s / 1e-6 s =
  // 5000 steps: 5000 * 45 * 1e-4 = 22.5 s, whatever steps the settled ones took
  EXPECT_NEAR(remaining_seconds_at_cap(r, 0, 1, 10, 0.9, 5e-3, 1), 22.5, 1e-12);
  // window 2: mean 1 / dt = (5e5 + 1e6) / 2, 3750 steps each: 16.875 s
  EXPECT_NEAR(remaining_seconds_at_cap(r, 0, 1, 10, 0.9, 5e-3, 2), 16.875, 1e-12);
  // window 3 (and the default, longer than the growth): mean 1 / dt = 5.8333e5
  EXPECT_NEAR(remaining_seconds_at_cap(r, 0, 1, 10, 0.9, 5e-3), 5e-3 * (1.75e6 / 3) * 45 * 1e-4, 1e-12);
  // against the settled steps' estimate: the cap's steps over the mean steps
  EXPECT_NEAR(remaining_seconds_at_cap(r, 0, 1, 10, 0.9, 5e-3, 1) / remaining_seconds(r, 0, 1, 10, 0.9, 1), 5.0,
              1e-12);
  // nothing to go on, nothing left, no cap
  EXPECT_EQ(remaining_seconds_at_cap(r, 3, 1, 10, 0.9, 5e-3), 0.0);
  EXPECT_EQ(remaining_seconds_at_cap(r, 0, 1, 4, 0.9, 5e-3), 0.0);
  EXPECT_EQ(remaining_seconds_at_cap(r, 0, 1, 10, 0.9, 0.0), 0.0);
}

// --stop-before weighs a collision's own steps to the cap at this pace.
TEST(ProgressEstimate, PaceIsThisRunsWallTimePerParticleStep) {
  // collisions 1-3, 1000 steps each, moving 2, 3, 4 spheres: 9000
  // particle-steps in 0.9 s
  const auto r = records({1000, 1000, 1000});
  EXPECT_NEAR(seconds_per_particle_step(r, 0, 1, 0.9), 1e-4, 1e-16);
  // fragments of M = 5: five times the spheres, a fifth of the time each
  EXPECT_NEAR(seconds_per_particle_step(r, 0, 5, 0.9), 2e-5, 1e-16);
  // a run that did collision 3 alone (4000 particle-steps) in 0.4 s
  EXPECT_NEAR(seconds_per_particle_step(r, 2, 1, 0.4), 1e-4, 1e-16);
  // a run that went on with collision 3 after 600 of its 1000 steps: 400
  // steps of 4 spheres in 0.16 s
  EXPECT_NEAR(seconds_per_particle_step(r, RunPart(2, 600), 1, 0.16), 1e-4, 1e-16);
  // and collisions 2 and 3 after 250 steps of 2: 750 * 3 + 1000 * 4 = 6250 in 0.625 s
  EXPECT_NEAR(seconds_per_particle_step(r, RunPart(1, 250), 1, 0.625), 1e-4, 1e-16);
  // nothing to go on before this run's first collision, or without time
  EXPECT_EQ(seconds_per_particle_step(r, 3, 1, 0.9), 0.0);
  EXPECT_EQ(seconds_per_particle_step(r, 0, 1, 0.0), 0.0);
  EXPECT_EQ(seconds_per_particle_step(records({0}), 0, 1, 1.0), 0.0);
}

TEST(ProgressEstimate, DurationsReadInTheUnitThatSuitsThem) {
  EXPECT_EQ(readable_duration(0.0), "0 s");
  EXPECT_EQ(readable_duration(119.0), "119 s");
  EXPECT_EQ(readable_duration(120.0), "2 min");
  EXPECT_EQ(readable_duration(1830.0), "30 min");
  EXPECT_EQ(readable_duration(7200.0), "2.0 h");
  EXPECT_EQ(readable_duration(45000.0), "12.5 h");
  EXPECT_EQ(readable_duration(172800.0), "2.0 d");
  EXPECT_EQ(readable_duration(186709.0), "2.2 d");
}

}  // namespace
}  // namespace dustagg
