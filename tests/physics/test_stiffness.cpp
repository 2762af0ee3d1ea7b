#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "physics/stiffness.hpp"
#include "state/sphere_store.hpp"
#include "support/config_error_key.hpp"

using namespace dustagg;

// SPEC: at 1000 K and v = 6.1 cm/s, k_in is about 1.05e3 g/s^2 for r_max = 0.1 um.
TEST(Stiffness, PaperValueAtThermalSpeed) {
  const double k = stiffness_k_in(StiffnessRule{}, 2.25, 1e-5, 6.1);
  EXPECT_NEAR(k, 1.052e3, 0.005e3);
  // below 1 cm/s the speed floor applies
  EXPECT_DOUBLE_EQ(stiffness_k_in(StiffnessRule{}, 2.25, 1e-5, 0.01), stiffness_k_in(StiffnessRule{}, 2.25, 1e-5, 1.0));
}

TEST(Stiffness, ReferenceTimeStep) {
  ContactParams p;
  p.k_in = 1.05e3;
  const double r = 1e-5, m = sphere_mass(r, 2.25);
  // k_in dmax r dominates F_vdw(h_min) here, so k_eff = k_in and dt = c sqrt(m/k_in)
  ASSERT_GT(p.k_in * 0.1 * r, vdw::force(p.h_min, r, r, p.hamaker));
  EXPECT_NEAR(reference_time_step(0.01, p, 0.1, r, r, m), 0.01 * std::sqrt(m / p.k_in), 1e-25);
  // a very soft spring: cohesion sets the scale
  p.k_in = 1e-3;
  const double k_eff = vdw::force(p.h_min, r, r, p.hamaker) / (0.1 * r);
  EXPECT_NEAR(reference_time_step(0.01, p, 0.1, r, r, m) / (0.01 * std::sqrt(m / k_eff)), 1.0, 1e-12);
}

TEST(ContactParamsValidation, NamesTheKey) {
  ContactParams p;
  p.k_out_over_k_in = 1.5;
  try {
    validate(p);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "contact.k_out_over_k_in");
    EXPECT_NE(std::string(e.what()).find("k_out may not exceed k_in"), std::string::npos);
  }
  auto key_of = [](const ContactParams& q) { return test::config_error_key([&] { validate(q); }); };
  p = ContactParams{};
  EXPECT_EQ(key_of(p), "");
  p.h_min = std::nan("");
  EXPECT_EQ(key_of(p), "contact.h_min");
  p = ContactParams{};
  p.mu_s = -0.1;
  EXPECT_EQ(key_of(p), "contact.mu_s");
  p = ContactParams{};
  p.mu_r = -0.1;
  EXPECT_EQ(key_of(p), "contact.mu_r");
  p = ContactParams{};
  p.k_in = 0.0;
  EXPECT_EQ(key_of(p), "contact.k_in");
  p = ContactParams{};
  p.hamaker = -1e-12;
  EXPECT_EQ(key_of(p), "contact.hamaker");
}
