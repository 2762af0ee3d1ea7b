// The `dustagg pair` command, run as a user would.
#include <gtest/gtest.h>

#include <vector>

#include <utility>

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
  // each bad option value is named as the option, with its value; none falls back to a default
  for (const auto& [args, named] : std::vector<std::pair<std::string, std::string>>{
           {"--r1 0", "'--r1': 0"},
           {"--speed -1", "'--speed': -1"},
           {"--temperature 0", "'--temperature': 0"},
           {"--speed 5 --temperature 1000", "either --speed or --temperature"},
           {"--gap -1e-5", "'--gap': -1e-05"},
           {"--gap inf", "'--gap': inf"},
           {"--max-time -1", "'--max-time': -1"},
           {"--b 2e-5", "'--b': 2e-05"}}) {
    r = run_dustagg("pair " + args);
    EXPECT_EQ(r.rc, 2) << args << ": " << r.out;
    EXPECT_NE(r.out.find(named), std::string::npos) << args << ": " << r.out;
  }
  r = run_dustagg("pair --set contact.k_out_over_k_in=2");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("k_out may not exceed k_in"), std::string::npos) << r.out;
}
