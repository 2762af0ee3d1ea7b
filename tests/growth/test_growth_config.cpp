// Growth configuration (io/read_growth_config.hpp): every bad input is a
// ConfigError naming the key (or the file).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "io/config.hpp"
#include "io/library_file.hpp"
#include "io/read_growth_config.hpp"

namespace dustagg {
namespace {

// Reads `toml` as a growth configuration and checks unknown keys, as the CLI does.
io::GrowthConfig read(const std::string& toml) {
  Config cfg = Config::from_string(toml, "test.toml");
  io::GrowthConfig g = io::read_growth_config(cfg);
  cfg.reject_unknown();
  return g;
}

// The key of the ConfigError that reading `toml` throws, with its message.
::testing::AssertionResult fails_naming(const std::string& toml, const std::string& key,
                                        const std::string& also = "") {
  try {
    read(toml);
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    if (e.key() != key) return ::testing::AssertionFailure() << "key '" << e.key() << "' instead of '" << key << "': " << msg;
    if (msg.find(key) == std::string::npos) return ::testing::AssertionFailure() << "message lacks the key: " << msg;
    if (!also.empty() && msg.find(also) == std::string::npos)
      return ::testing::AssertionFailure() << "message lacks '" << also << "': " << msg;
    return ::testing::AssertionSuccess() << msg;
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "not a ConfigError: " << e.what();
  }
  return ::testing::AssertionFailure() << "accepted";
}

TEST(GrowthConfig, DefaultsAreThePapersSmallRun) {
  const io::GrowthConfig g = read("");
  EXPECT_EQ(g.plan.N, 30u);
  EXPECT_EQ(g.plan.M, 1u);
  EXPECT_EQ(g.plan.C, 30u);
  EXPECT_EQ(g.plan.mode, GrowthMode::collisions);
  EXPECT_EQ(g.plan.seed, 1u);
  EXPECT_EQ(g.collision.temperature, 1000.0);
  EXPECT_EQ(g.collision.max_time, 5e-4);
  EXPECT_FALSE(g.collision.fixed_duration);
  EXPECT_EQ(g.plan.radii.kind, MonomerRadii::Kind::lognormal);
  EXPECT_EQ(g.plan.radii.r0, 1e-5);
  EXPECT_EQ(g.plan.radii.sigma, 0.2);
  EXPECT_EQ(g.collision.max_retries, 10);
  EXPECT_EQ(g.collision.connect_factor, 1.01);
  EXPECT_EQ(g.collision.near_gap, 0.01);  // the near-contact check is on (results/validation)
  EXPECT_EQ(read("[collision]\nnear_gap = 0\n").collision.near_gap, 0.0);
  EXPECT_EQ(read("[collision]\nnear_gap = 0.05\n").collision.near_gap, 0.05);
}

TEST(GrowthConfig, ValuesAreRead) {
  const io::GrowthConfig g = read(
      "[growth]\nN = 20\nM = 5\nT = 300\nseed = 9\nmode = \"sticking\"\nlibrary = \"lib\"\n"
      "[monomer]\ndistribution = \"constant\"\nr0 = 2e-5\n"
      "[collision]\nduration = \"fixed\"\nmax_time = 1e-4\ninitial_gap = 3e-6\nmax_retries = 4\n");
  EXPECT_EQ(g.plan.N, 20u);
  EXPECT_EQ(g.plan.M, 5u);
  EXPECT_EQ(g.plan.C, 4u);
  EXPECT_EQ(g.collision.temperature, 300.0);
  EXPECT_EQ(g.plan.seed, 9u);
  EXPECT_EQ(g.plan.mode, GrowthMode::sticking);
  EXPECT_EQ(g.library_dir, "lib");
  EXPECT_EQ(g.plan.radii.kind, MonomerRadii::Kind::constant);
  EXPECT_EQ(g.plan.radii.r0, 2e-5);
  EXPECT_TRUE(g.collision.fixed_duration);
  EXPECT_EQ(g.collision.max_time, 1e-4);
  EXPECT_EQ(g.collision.initial_gap, 3e-6);
  EXPECT_EQ(g.collision.max_retries, 4);
  // N and C only: M derived; C and M only: N derived
  EXPECT_EQ(read("[growth]\nN = 12\nC = 12\n").plan.M, 1u);
  EXPECT_EQ(read("[growth]\nN = 12\nC = 4\nlibrary = \"x\"\n").plan.M, 3u);
  EXPECT_EQ(read("[growth]\nM = 2\nC = 4\nlibrary = \"x\"\n").plan.N, 8u);
  EXPECT_EQ(read("[growth]\nN = 7\n").plan.C, 7u);
  // weld: off by default, read as given
  EXPECT_FALSE(read("[growth]\nN = 7\n").plan.weld);
  EXPECT_TRUE(read("[growth]\nN = 10\nM = 5\nlibrary = \"x\"\nweld = true\n").plan.weld);
}

TEST(GrowthConfig, BadValuesNameTheirKey) {
  EXPECT_TRUE(fails_naming("[growth]\nNN = 10\n", "growth.NN", "unknown"));
  EXPECT_TRUE(fails_naming("[growth]\nN = 10\n[colision]\nmax_time = 1e-4\n", "colision.max_time"));
  EXPECT_TRUE(fails_naming("[growth]\nT = -5\n", "growth.T"));
  EXPECT_TRUE(fails_naming("[growth]\nT = 0\n", "growth.T"));
  EXPECT_TRUE(fails_naming("[growth]\nN = 10\nM = 3\nlibrary = \"x\"\n", "growth.M", "N = 10"));
  EXPECT_TRUE(fails_naming("[growth]\nN = 10\nM = 2\nC = 3\nlibrary = \"x\"\n", "growth.N"));
  EXPECT_TRUE(fails_naming("[growth]\nN = 10\nC = 4\n", "growth.C"));
  EXPECT_TRUE(fails_naming("[growth]\nN = 0\n", "growth.N"));
  EXPECT_TRUE(fails_naming("[growth]\nN = -3\n", "growth.N"));
  EXPECT_TRUE(fails_naming("[growth]\nN = 10\nM = 2\n", "growth.library"));
  EXPECT_TRUE(fails_naming("[growth]\nmode = \"bogus\"\n", "growth.mode", "bogus"));
  EXPECT_TRUE(fails_naming("[monomer]\ndistribution = \"bogus\"\n", "monomer.distribution", "bogus"));
  EXPECT_TRUE(fails_naming("[growth]\nseed = -1\n", "growth.seed"));
  EXPECT_TRUE(fails_naming("[collision]\nduration = \"forever\"\n", "collision.duration"));
  EXPECT_TRUE(fails_naming("[collision]\nmax_time = 0\n", "collision.max_time"));
  EXPECT_TRUE(fails_naming("[collision]\ninitial_gap = -1e-6\n", "collision.initial_gap"));
  EXPECT_TRUE(fails_naming("[collision]\nmax_retries = -1\n", "collision.max_retries"));
  EXPECT_TRUE(fails_naming("[collision]\nconnect_factor = 0.5\n", "collision.connect_factor"));
  EXPECT_TRUE(fails_naming("[collision]\ncheck_every = 0\n", "collision.check_every"));
  EXPECT_TRUE(fails_naming("[collision]\nnear_gap = -0.01\n", "collision.near_gap"));
  EXPECT_TRUE(fails_naming("[monomer]\nr0 = -1e-5\n", "monomer.r0"));
  EXPECT_TRUE(fails_naming("[output]\npath = \"\"\n", "output.path"));
}

TEST(GrowthConfig, WrongTypesAreErrorsNotDefaults) {
  // a string where a number belongs must not silently become the default;
  // the error names the key and says what it must be
  auto error_of = [](const std::string& toml) -> std::pair<std::string, std::string> {
    try {
      read(toml);
    } catch (const ConfigError& e) {
      return {e.key(), e.what()};
    }
    return {"", ""};
  };
  const auto t = error_of("[growth]\nT = \"hot\"\n");
  EXPECT_EQ(t.first, "growth.T");
  EXPECT_NE(t.second.find("must be a number"), std::string::npos) << t.second;
  const auto n = error_of("[growth]\nN = 2.5\n");
  EXPECT_EQ(n.first, "growth.N");
  EXPECT_NE(n.second.find("must be a whole number"), std::string::npos) << n.second;
  const auto w = error_of("[growth]\nweld = \"yes\"\n");
  EXPECT_EQ(w.first, "growth.weld");
  EXPECT_NE(w.second.find("must be true or false"), std::string::npos) << w.second;
}

// Small values keep their digits in the message (std::to_string showed 1e-7 as "-0.000000").
TEST(GrowthConfig, BadSmallValuesAreShownWithTheirDigits) {
  try {
    read("[monomer]\nr0 = -1e-7\n");
    FAIL() << "a negative radius was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "monomer.r0");
    EXPECT_NE(std::string(e.what()).find("-1e-07"), std::string::npos) << e.what();
  }
  EXPECT_EQ(number_text(-4.7e-12), "-4.7e-12");
  EXPECT_EQ(number_text(0.1), "0.1");
  EXPECT_EQ(number_text(std::nan("")), "nan");
}

TEST(GrowthConfig, MissingLibraryDirectoryNamesTheFile) {
  const std::string dir = "/nonexistent/dustagg_library_xyz";
  try {
    io::read_library(dir, 2.25);
    FAIL() << "missing library accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "growth.library");
    EXPECT_NE(std::string(e.what()).find(dir), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dustagg
