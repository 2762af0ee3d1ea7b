#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "io/config.hpp"
#include "io/read_engine_config.hpp"

using namespace dustagg;

namespace {
std::string error_key(const std::string& toml_text) {
  try {
    Config c = Config::from_string(toml_text, "test.toml");
    read_engine_config(c);
    c.reject_unknown();
  } catch (const ConfigError& e) {
    return e.key();
  }
  return "";
}
}  // namespace

TEST(Config, DefaultsAreThePapers) {
  Config c;
  const EngineConfig e = read_engine_config(c);
  EXPECT_DOUBLE_EQ(e.density, 2.25);
  EXPECT_DOUBLE_EQ(e.contact.hamaker, 4.7e-12);
  EXPECT_DOUBLE_EQ(e.contact.h_min, 5e-6);
  EXPECT_DOUBLE_EQ(e.contact.k_out_over_k_in, 0.4);
  EXPECT_DOUBLE_EQ(e.contact.mu_s, 0.1);
  EXPECT_DOUBLE_EQ(e.contact.mu_r, 1e-5);
  EXPECT_DOUBLE_EQ(e.stiffness.kappa, 3000.0);
  EXPECT_DOUBLE_EQ(e.c, 0.01);
  EXPECT_FALSE(e.fixed_k_in.has_value());
}

TEST(Config, ReadsValuesAndOverrides) {
  Config c = Config::from_string("[contact]\nmu_s = 0.3\nk_in = 500\n[engine]\npair_search = \"exact\"\n");
  c.set("contact.mu_r=2e-5");
  c.set("engine.c=0.02");
  const EngineConfig e = read_engine_config(c);
  c.reject_unknown();
  EXPECT_DOUBLE_EQ(e.contact.mu_s, 0.3);
  EXPECT_DOUBLE_EQ(e.contact.mu_r, 2e-5);
  EXPECT_DOUBLE_EQ(*e.fixed_k_in, 500.0);
  EXPECT_DOUBLE_EQ(e.c, 0.02);
  EXPECT_TRUE(e.exact_pairs);
  // the resolved table records what was used
  EXPECT_DOUBLE_EQ(c.resolved()["contact"]["mu_s"].value_or(0.0), 0.3);
  EXPECT_DOUBLE_EQ(c.resolved()["material"]["density"].value_or(0.0), 2.25);
}

TEST(Config, BadValuesNameTheKey) {
  EXPECT_EQ(error_key("[contact]\nmu_z = 0.1\n"), "contact.mu_z");   // unknown key (typo)
  EXPECT_EQ(error_key("[contatc]\nmu_s = 0.1\n"), "contatc.mu_s");   // unknown table
  EXPECT_EQ(error_key("[contact]\nmu_s = \"high\"\n"), "contact.mu_s");
  EXPECT_EQ(error_key("[contact]\nmu_s = nan\n"), "contact.mu_s");
  EXPECT_EQ(error_key("[contact]\nk_out_over_k_in = 1.5\n"), "contact.k_out_over_k_in");
  EXPECT_EQ(error_key("[contact]\nh_min = -1e-6\n"), "contact.h_min");
  EXPECT_EQ(error_key("[contact]\nk_in = 0\n"), "contact.k_in");
  EXPECT_EQ(error_key("[material]\ndensity = 0\n"), "material.density");
  EXPECT_EQ(error_key("[engine]\npair_search = \"octree\"\n"), "engine.pair_search");
  EXPECT_EQ(error_key("[contact]\nsliding_law = \"static\"\n"), "contact.sliding_law");
  EXPECT_EQ(error_key("[engine]\nc = 0.5\n"), "engine.c");
  EXPECT_EQ(error_key("[contact]\ncohesion = 1\n"), "contact.cohesion");
  EXPECT_EQ(error_key("[contact\nmu_s = 1\n"), "config");  // syntax error
  EXPECT_EQ(error_key("[contact]\nmu_s = 0.2\n"), "");       // and a good one passes
}

TEST(Config, UnknownKeyMessageListsKnownKeys) {
  Config c = Config::from_string("[contact]\nmu_z = 0.1\n", "run.toml");
  read_engine_config(c);
  try {
    c.reject_unknown();
    FAIL();
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("run.toml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("contact.mu_s"), std::string::npos) << msg;
  }
}

TEST(Config, SetRejectsMalformedAssignment) {
  Config c;
  EXPECT_THROW(c.set("contact.mu_s"), ConfigError);
  EXPECT_THROW(c.set("=3"), ConfigError);
  c.set("engine.pair_search=exact");  // bare word: a string
  EXPECT_TRUE(read_engine_config(c).exact_pairs);
}

namespace {
std::string unknown_key_message(Config& c) {
  read_engine_config(c);
  try {
    c.reject_unknown();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Config, UnknownKeyNamesWhereItCameFrom) {
  // from the file, even when other keys were set on the command line
  Config a = Config::from_string("[contact]\nmu_z = 0.1\n", "run.toml");
  a.set("contact.mu_s=0.2");
  a.set_string("engine.pair_search", "exact");
  std::string m = unknown_key_message(a);
  EXPECT_NE(m.find("'contact.mu_z': unknown key in run.toml"), std::string::npos) << m;
  EXPECT_EQ(m.find("--set"), std::string::npos) << m;
  // from --set, a key or a table of keys
  Config b = Config::from_string("[contact]\nmu_s = 0.1\n", "run.toml");
  b.set("contact.mu_z=0.1");
  m = unknown_key_message(b);
  EXPECT_NE(m.find("'contact.mu_z': unknown key in --set"), std::string::npos) << m;
  EXPECT_EQ(m.find("run.toml"), std::string::npos) << m;
  Config t;
  t.set("contact={mu_s=0.2, mu_y=1}");
  m = unknown_key_message(t);
  EXPECT_NE(m.find("'contact.mu_y': unknown key in --set"), std::string::npos) << m;
  // a key that only shares the prefix of a set one came from the file
  Config p = Config::from_string("[contact]\nmu_s_x = 0.1\n", "run.toml");
  p.set("contact.mu_s=0.2");
  m = unknown_key_message(p);
  EXPECT_NE(m.find("'contact.mu_s_x': unknown key in run.toml"), std::string::npos) << m;
}
