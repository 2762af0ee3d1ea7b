// SPEC section 8: equal touching spheres of radius 1, solid convention.
//
// Derivations (m = mass of one sphere, r = 1, a_eff^3 = N):
//  single sphere: I1 = I2 = I3 = 0.4 m, 0.4 M a_eff^2 = 0.4 m -> alpha = (1,1,1);
//    a = b = c = 1 = a_eff, P_abc = 0; R_KBM = 1, P_KBM = 0; A = S = 1.
//  dimer (centres at +-1 on x): I about the axis 2 * 0.4 m = 0.8 m; about a
//    perpendicular axis 0.8 m + 2 m * 1^2 = 2.8 m. With 0.4 M a_eff^2 =
//    0.8 m 2^(2/3): alpha = (3.5, 3.5, 1) / 2^(2/3). Then a = sqrt(6),
//    b = c = 1, P_abc = 1 - 2/sqrt6; R_KBM^2 = 8/3, P_KBM = 1 - 2 (3/8)^(3/2)
//    = 1 - 3 sqrt6/16; A = sqrt(3.5 / 1) = sqrt 3.5, S = 3.5/sqrt(3.5) = sqrt 3.5.
//  chain of 3 (centres -2, 0, 2): axial 3 * 0.4 m = 1.2 m; perpendicular
//    1.2 m + 2 m * 2^2 = 9.2 m; 0.4 M a_eff^2 = 1.2 m 9^(1/3):
//    alpha = (23/3, 23/3, 1) / 9^(1/3). With a_eff^2 = 9^(1/3):
//    a^2 = 46/3 - 1 = 43/3, b^2 = c^2 = 1, so P_abc = 1 - 3/sqrt(43/3)
//    = 1 - 3 sqrt(3/43); R_KBM^2 = (46/3 + 1)/3 = 49/9, R_KBM = 7/3,
//    P_KBM = 1 - 3 (3/7)^3 = 262/343; A = sqrt((23/3)/1), S = (23/3)/sqrt(23/3).
//  All re-derived independently with numpy (eigvalsh of the tensor) before
//  being trusted: they agree to 1e-15.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "core/quaternion.hpp"
#include "metrics/aggregate_metrics.hpp"
#include "metrics/cross_section.hpp"
#include "test_shapes.hpp"

using namespace dustagg;
using namespace dustagg::metrics;

namespace {
constexpr double kTol = 1e-9;
const double pi = constants::pi;

StructureMetrics solid(const test_shapes::Spheres& s) { return compute_metrics(s.x, s.r, {}); }
}  // namespace

TEST(SpecVectors, SingleSphere) {
  const auto m = solid(test_shapes::chain(1));
  EXPECT_NEAR(m.a_eff, 1.0, kTol);
  for (double a : m.alpha) EXPECT_NEAR(a, 1.0, kTol);
  EXPECT_NEAR(m.a, 1.0, kTol);
  EXPECT_NEAR(m.b, 1.0, kTol);
  EXPECT_NEAR(m.c, 1.0, kTol);
  EXPECT_NEAR(m.P_abc, 0.0, kTol);
  EXPECT_NEAR(m.P_KBM, 0.0, kTol);
  EXPECT_NEAR(m.asymmetry, 1.0, kTol);
  EXPECT_NEAR(m.stretch, 1.0, kTol);
  // One disc of area pi in every direction: exact, not only to quadrature.
  EXPECT_NEAR(m.mean_area, pi, 1e-12);
  EXPECT_NEAR(m.P_gcs, 0.0, 1e-12);
  EXPECT_EQ(m.coordination, 0.0);
}

TEST(SpecVectors, Dimer) {
  const auto m = solid(test_shapes::chain(2));
  EXPECT_NEAR(m.alpha[0], 3.5 / std::cbrt(4.0), kTol);
  EXPECT_NEAR(m.alpha[1], 3.5 / std::cbrt(4.0), kTol);
  EXPECT_NEAR(m.alpha[2], 1.0 / std::cbrt(4.0), kTol);
  EXPECT_NEAR(m.a, std::sqrt(6.0), kTol);
  EXPECT_NEAR(m.b, 1.0, kTol);
  EXPECT_NEAR(m.c, 1.0, kTol);
  EXPECT_NEAR(m.P_abc, 1.0 - 2.0 / std::sqrt(6.0), kTol);
  EXPECT_NEAR(m.P_abc, 0.183503, 5e-7);
  EXPECT_NEAR(m.P_KBM, 1.0 - 3.0 * std::sqrt(6.0) / 16.0, kTol);
  EXPECT_NEAR(m.P_KBM, 0.540721, 5e-7);
  EXPECT_NEAR(m.asymmetry, std::sqrt(3.5), kTol);
  EXPECT_NEAR(m.stretch, std::sqrt(3.5), kTol);
  EXPECT_NEAR(m.asymmetry, 1.870829, 5e-7);
  EXPECT_EQ(m.coordination, 1.0);
}

TEST(SpecVectors, StraightChainOfThree) {
  const auto m = solid(test_shapes::chain(3));
  EXPECT_NEAR(m.alpha[0], 23.0 / 3.0 / std::cbrt(9.0), kTol);
  EXPECT_NEAR(m.alpha[2], 1.0 / std::cbrt(9.0), kTol);
  EXPECT_NEAR(m.P_abc, 1.0 - 3.0 * std::sqrt(3.0 / 43.0), kTol);
  EXPECT_NEAR(m.P_abc, 0.207594, 5e-7);
  EXPECT_NEAR(m.P_KBM, 262.0 / 343.0, kTol);
  EXPECT_NEAR(m.P_KBM, 0.763848, 5e-7);
  EXPECT_NEAR(m.asymmetry, std::sqrt(23.0 / 3.0), kTol);
  EXPECT_NEAR(m.stretch, std::sqrt(23.0 / 3.0), kTol);
  EXPECT_NEAR(m.asymmetry, 2.768875, 5e-7);
  EXPECT_NEAR(m.coordination, 4.0 / 3.0, kTol);
}

// Dimer cross-section. Along a direction at angle theta to the axis the two
// unit discs are 2 sin(theta) apart; union area 2 pi - lens(2 sin theta) with
// lens(s) = 2 acos(s/2) - (s/2) sqrt(4 - s^2). Averaging over the sphere,
// int_0^{pi/2} [2 pi - lens(2 sin t)] sin t dt = pi + 8/3 (SPEC; checked by
// numerical quadrature to 1e-11). P_gcs = 1 - 2 (pi / (pi + 8/3))^(3/2) = 0.204416.
TEST(SpecVectors, DimerCrossSection) {
  const double exact = pi + 8.0 / 3.0;
  const auto s = test_shapes::chain(2);
  // Default 200 directions, dimer axis on the spiral's pole (principal frame):
  // measured relative error 5.9e-5; bound 1e-4. P_gcs error = 1.5 (1 - P) x
  // relative error of <A> = 1.2 x 5.9e-5 -> bound 1e-4.
  const auto m = solid(s);
  EXPECT_NEAR(m.mean_area / exact - 1.0, 0.0, 1e-4);
  EXPECT_NEAR(m.P_gcs, 1.0 - 2.0 * std::pow(pi / exact, 1.5), 1e-4);
  EXPECT_NEAR(m.P_gcs, 0.204416, 1e-4);
  // More directions converge as ~n^-1.5: 3200 -> measured 9.3e-7.
  const double fine = mean_projected_area(std::vector<Vec3>{{0, 0, -1}, {0, 0, 1}}, s.r, 3200);
  EXPECT_NEAR(fine / exact - 1.0, 0.0, 2e-6);
}

// Beyond SPEC's table: shapes whose values are closed-form too, chosen so that
// what the table cannot see is seen (the table's shapes all have alpha1 =
// alpha2, where A = S and alpha1, alpha2 may be swapped unnoticed).
//
// A 3 x 2 sheet of touching unit spheres (centres x in {-2, 0, 2}, y in
// {-1, 1}, z = 0; m = 1 each): sum x^2 = 16, sum y^2 = 6, self terms 6 * 0.4
// = 2.4, so I = (22, 16, 6) + 2.4 = (24.4, 18.4, 8.4) about z, y, x, and with
// 0.4 M a_eff^2 = 2.4 u, u = a_eff^2 = 6^(2/3): alpha = (61, 46, 21) / (6 u),
// three distinct values. Then a^2 = (61 + 46 - 21)/6 = 43/3, b^2 = 36/6 = 6,
// c^2 = 6/6 = 1, P_abc = 1 - 6 / sqrt(86); R_KBM^2 = 128/18 = 64/9, P_KBM =
// 1 - 6 (3/8)^3 = 175/256; R_g^2 = (3/5) 64/9 = 64/15 (= sum d^2 / N + 0.6 =
// 22/6 + 0.6); A = sqrt(61 / (46 + 21 - 61)) = sqrt(61/6), S = 46 / sqrt(61 *
// 21); 7 touching pairs, coordination 14/6. Turned and moved off the origin,
// so that the principal axes are not the coordinate axes.
TEST(ClosedFormShapes, SheetOfThreeByTwoHasThreeDistinctMoments) {
  test_shapes::Spheres s;
  const Quat q = normalised({0.9, {0.3, -0.5, 0.7}});
  const Vec3 shift{5.0, -3.0, 2.0};
  for (double x : {-2.0, 0.0, 2.0})
    for (double y : {-1.0, 1.0}) s.add(rotate(q, Vec3{x, y, 0.0}) + shift);
  const auto m = solid(s);
  const double u = std::cbrt(36.0);
  EXPECT_NEAR(m.alpha[0], 61.0 / (6.0 * u), kTol);
  EXPECT_NEAR(m.alpha[1], 46.0 / (6.0 * u), kTol);
  EXPECT_NEAR(m.alpha[2], 21.0 / (6.0 * u), kTol);
  EXPECT_NEAR(m.a, std::sqrt(43.0 / 3.0), kTol);
  EXPECT_NEAR(m.b, std::sqrt(6.0), kTol);
  EXPECT_NEAR(m.c, 1.0, kTol);
  EXPECT_NEAR(m.b_over_a, std::sqrt(18.0 / 43.0), kTol);
  EXPECT_NEAR(m.c_over_a, std::sqrt(3.0 / 43.0), kTol);
  EXPECT_NEAR(m.P_abc, 1.0 - 6.0 / std::sqrt(86.0), kTol);
  EXPECT_NEAR(m.R_KBM, 8.0 / 3.0, kTol);
  EXPECT_NEAR(m.P_KBM, 175.0 / 256.0, kTol);
  EXPECT_NEAR(m.R_g, std::sqrt(64.0 / 15.0), kTol);
  EXPECT_NEAR(m.asymmetry, std::sqrt(61.0 / 6.0), kTol);
  EXPECT_NEAR(m.stretch, 46.0 / std::sqrt(61.0 * 21.0), kTol);
  EXPECT_NEAR(m.coordination, 14.0 / 6.0, kTol);
  const double threshold = 1.0 + 0.49 / std::pow(6.0 / std::sqrt(86.0), 4.0 / 3.0);
  EXPECT_NEAR(m.draine_threshold, threshold, kTol);
  EXPECT_NEAR(m.draine_margin, std::sqrt(61.0 / 6.0) - threshold, kTol);
  EXPECT_TRUE(m.draine_satisfied);  // 3.189 >= 1.874
}

// Unequal radii: radii 1 and 2 touching (centres 3 apart); masses go as r^3
// (1 and 8, M = 9), so the centre of mass is 8/3 from the small sphere and
// 1/3 from the large one. Axial I = 0.4 (1 + 8 * 4) = 13.2; perpendicular
// 13.2 + 64/9 + 8/9 = 21.2; 0.4 M a_eff^2 = 3.6 a_eff^2 with a_eff^3 = 9.
// So a^2 = (2 * 21.2 - 13.2)/3.6 = 73/9, b^2 = c^2 = 13.2/3.6 = 11/3, P_abc =
// 1 - 9 / (sqrt(73)/3 * 11/3) = 1 - 81 / (11 sqrt 73); R_KBM^2 = (42.4 +
// 13.2)/10.8 = 139/27; R_g^2 = (3/5) 139/27 = 139/45 (= (64/9 + 8/9)/9 +
// 0.6 * 33/9); A = S = sqrt(21.2/13.2) = sqrt(53/33). Weighting the spheres
// equally instead of by mass would give other values throughout.
TEST(ClosedFormShapes, UnequalDimerIsMassWeighted) {
  test_shapes::Spheres s;
  s.add({0.0, 0.0, 0.0}, 1.0);
  s.add({0.0, 3.0, 0.0}, 2.0);
  const auto m = solid(s);
  EXPECT_NEAR(m.a_eff, std::cbrt(9.0), kTol);
  EXPECT_NEAR(m.centre_of_mass.y, 8.0 / 3.0, kTol);
  const double u = std::cbrt(81.0);  // a_eff^2
  EXPECT_NEAR(m.alpha[0], 21.2 / (3.6 * u), kTol);
  EXPECT_NEAR(m.alpha[1], 21.2 / (3.6 * u), kTol);
  EXPECT_NEAR(m.alpha[2], 13.2 / (3.6 * u), kTol);
  EXPECT_NEAR(m.a, std::sqrt(73.0) / 3.0, kTol);
  EXPECT_NEAR(m.b, std::sqrt(11.0 / 3.0), kTol);
  EXPECT_NEAR(m.c, std::sqrt(11.0 / 3.0), kTol);
  EXPECT_NEAR(m.P_abc, 1.0 - 81.0 / (11.0 * std::sqrt(73.0)), kTol);
  EXPECT_NEAR(m.R_KBM, std::sqrt(139.0 / 27.0), kTol);
  EXPECT_NEAR(m.P_KBM, 1.0 - 9.0 / std::pow(139.0 / 27.0, 1.5), kTol);
  EXPECT_NEAR(m.R_g, std::sqrt(139.0 / 45.0), kTol);
  EXPECT_NEAR(m.asymmetry, std::sqrt(53.0 / 33.0), kTol);
  EXPECT_NEAR(m.stretch, std::sqrt(53.0 / 33.0), kTol);
  EXPECT_EQ(m.coordination, 1.0);
}
