// The `dustagg pair` command, run as a user would.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

using dustagg::testing::CommandResult;
using dustagg::testing::run_dustagg;

TEST(CliPair, ElasticBounceReportsRestitution) {
  const CommandResult r = run_dustagg("pair --no-cohesion --no-friction --speed 10 --r2 5e-6");
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["outcome"], "bounced");
  EXPECT_NEAR(j["restitution"].get<double>(), std::sqrt(0.4), 0.01 * std::sqrt(0.4));
  EXPECT_GT(j["steps"].get<long>(), 100);
  EXPECT_EQ(j["config"]["contact"]["cohesion"], false);
}

TEST(CliPair, ThermalMonomersStick) {
  const CommandResult r = run_dustagg("pair --temperature 1000");
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["outcome"], "stuck");
  EXPECT_GT(j["final_overlap_cm"].get<double>(), 0.0);
}

TEST(CliPair, BadInputIsAClearError) {
  CommandResult r = run_dustagg("pair --set contact.mu_z=1");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("contact.mu_z"), std::string::npos) << r.out;
  r = run_dustagg("pair --r1 0");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.out.find("r1"), std::string::npos) << r.out;
  r = run_dustagg("pair --set contact.k_out_over_k_in=2");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("k_out may not exceed k_in"), std::string::npos) << r.out;
}
