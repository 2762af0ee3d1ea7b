// The progress line from inside a long collision (growth/collision_progress.hpp).
#include <gtest/gtest.h>

#include <string>

#include "growth/collision_progress.hpp"

namespace dustagg {
namespace {

// A check of an attempt with dt = 1e-11 s and the cap at 5e-4 s (5e7 steps).
CollisionCheck check(std::uint64_t steps, std::uint32_t attempt = 0) {
  CollisionCheck c;
  c.attempt = attempt;
  c.dt = 1e-11;
  c.max_steps = 50000000;
  c.steps = steps;
  c.time = static_cast<double>(steps) * c.dt;
  c.contacts = 7;
  c.internal_energy = 3e-9;
  c.energy_scale = 1e-6;
  return c;
}

TEST(CollisionProgress, ALineEveryIntervalWithTheTimeToTheCapAtTheAttemptsOwnPace) {
  CollisionProgressLine p("[grow seed 1]", 60.0, 299);
  EXPECT_FALSE(p.at(check(200), 218, 1000.0)) << "the first check starts the clock";
  EXPECT_FALSE(p.at(check(400), 218, 1059.9)) << "a line before the interval passed";
  // 60 s for 1e7 - 200 steps: the 4e7 steps left take 4e7 * 60 / (1e7 - 200) s
  const auto line = p.at(check(10000000), 218, 1060.0);
  ASSERT_TRUE(line);
  EXPECT_EQ(*line,
            "[grow seed 1] 218/299 in progress: t=0.0001 s of 0.0005 s (20%) steps=10000000 contacts=7 "
            "E_int/E=0.003 wall 60 s, 4 min more at the cap");
  EXPECT_FALSE(p.at(check(10000200), 218, 1100.0)) << "the interval counts from the last line";
  EXPECT_TRUE(p.at(check(20000000), 218, 1120.0));
}

TEST(CollisionProgress, ANewCollisionOrAttemptStartsTheClockAgain) {
  CollisionProgressLine p("[x]", 10.0, 9);
  EXPECT_FALSE(p.at(check(200), 3, 0.0));
  EXPECT_TRUE(p.at(check(1000), 3, 10.0));
  EXPECT_FALSE(p.at(check(200), 4, 20.0)) << "collision 4 starts";
  EXPECT_FALSE(p.at(check(200, 1), 4, 40.0)) << "its second attempt starts";
  const auto line = p.at(check(2000, 1), 4, 50.0);
  ASSERT_TRUE(line);
  EXPECT_NE(line->find("[x] 4/9 in progress attempt 2: "), std::string::npos) << *line;
  EXPECT_NE(line->find("wall 10 s,"), std::string::npos) << *line;
}

}  // namespace
}  // namespace dustagg
