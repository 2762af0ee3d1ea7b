#include <gtest/gtest.h>

#include <cmath>

#include "physics/van_der_waals.hpp"

namespace vdw = dustagg::vdw;

namespace {
constexpr double A = 4.7e-12;
constexpr double r0 = 1e-5;
}  // namespace

// F = dU/dh, checked by central differences over gaps and radius ratios.
TEST(VanDerWaals, ForceIsDerivativeOfPotential) {
  for (double ratio : {1.0, 0.5, 0.25, 2.0}) {
    const double ri = r0, rj = ratio * r0;
    for (double h_over_r : {0.05, 0.5, 1.0, 3.0, 10.0}) {
      const double h = h_over_r * r0;
      const double e = 1e-5 * h;
      const double numeric = (vdw::potential(h + e, ri, rj, A) - vdw::potential(h - e, ri, rj, A)) / (2 * e);
      EXPECT_NEAR(vdw::force(h, ri, rj, A) / numeric, 1.0, 1e-6) << "ratio " << ratio << " h/r " << h_over_r;
    }
  }
}

// Equal spheres at h = r/2: d1 = 9/4 r^2, d2 = 25/4 r^2, F = (A/6) 64 r^6 (5r/2) / (81/16 * 625/16 r^8)
TEST(VanDerWaals, ClosedFormAtHalfRadius) {
  const double expected = (A / 6.0) * 64.0 * 2.5 / (81.0 / 16.0 * 625.0 / 16.0) / r0;
  EXPECT_NEAR(vdw::force(0.5 * r0, r0, r0, A) / expected, 1.0, 1e-14);
}

// Far apart the Hamaker spheres attract like -(16/9) A ri^3 rj^3 / D^6 with D the centre distance.
TEST(VanDerWaals, FarFieldLimit) {
  const double ri = r0, rj = 0.6 * r0;
  const double D = 300 * r0;
  const double h = D - ri - rj;
  const double u_far = -(16.0 / 9.0) * A * std::pow(ri * rj, 3) / std::pow(D, 6);
  EXPECT_NEAR(vdw::potential(h, ri, rj, A) / u_far, 1.0, 1e-3);
  EXPECT_NEAR(vdw::force(h, ri, rj, A) / (6 * -u_far / D), 1.0, 1e-3);
}

// The spec's statement: equal spheres fall to 1e-4 of the contact value at a gap of about 5 r.
TEST(VanDerWaals, FallsToOneInTenThousandNearFiveRadii) {
  const double f0 = vdw::force(0.5 * r0, r0, r0, A);
  const double ratio = vdw::force(5.0 * r0, r0, r0, A) / f0;
  EXPECT_GT(ratio, 0.5e-4);
  EXPECT_LT(ratio, 2e-4);
}

// The applied law clamps h at h_min; its potential is continuous there and
// has slope F(h_min) below it.
TEST(VanDerWaals, AppliedPotentialIsConsistentWithAppliedForce) {
  const double ri = r0, rj = 0.7 * r0, h_min = 0.5 * r0;
  const double below = vdw::applied_potential(h_min - 1e-12, ri, rj, A, h_min);
  const double above = vdw::applied_potential(h_min + 1e-12, ri, rj, A, h_min);
  // the two points are 2e-12 cm apart, so they differ by F(h_min) * 2e-12
  EXPECT_NEAR(below, above, 1.01 * 2e-12 * vdw::force(h_min, ri, rj, A));
  for (double gap : {-0.01 * r0, 0.0, 0.2 * r0, 0.8 * r0, 2.0 * r0}) {
    const double e = 1e-6 * r0;
    const double slope = (vdw::applied_potential(gap + e, ri, rj, A, h_min) -
                          vdw::applied_potential(gap - e, ri, rj, A, h_min)) / (2 * e);
    EXPECT_NEAR(slope / vdw::applied_force(gap, ri, rj, A, h_min), 1.0, 1e-5) << gap;
  }
  EXPECT_DOUBLE_EQ(vdw::applied_force(-0.01 * r0, ri, rj, A, h_min), vdw::force(h_min, ri, rj, A));
}
