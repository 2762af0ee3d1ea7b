// The random ingredients of a collision: Maxwell-Boltzmann speeds, isotropic
// directions, offsets uniform over the square +-R_t, uniform rotations
// (SPEC section 5), and lognormal monomer radii (SPEC section 1). All streams are seeded, so every check is deterministic;
// the bounds are 5 standard errors (or chi-square / KS at p ~ 1e-4), which a
// correct sampler fails with negligible probability for a given seed and a
// wrong one (e.g. a factor sqrt(2) in the scale, a disc instead of a square,
// directions uniform in angle) fails by tens of standard errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "growth/aim.hpp"
#include "growth/thermal_speed.hpp"
#include "state/monomer_radii.hpp"
#include "state/sphere_store.hpp"

namespace dustagg {
namespace {

constexpr int n_draws = 200000;

// Pearson chi-square of counts against equal expectations; returns the
// statistic. For k bins the 1e-4 upper quantile is about k - 1 + 4.6 sqrt(2(k - 1)) + 8.
double chi_square_uniform(const std::vector<long>& counts, double total) {
  const double e = total / static_cast<double>(counts.size());
  double chi2 = 0;
  for (long c : counts) chi2 += (c - e) * (c - e) / e;
  return chi2;
}
double chi_square_limit(std::size_t bins) {
  const double dof = static_cast<double>(bins - 1);
  return dof + 4.6 * std::sqrt(2 * dof) + 8;
}

// 3-D Maxwell-Boltzmann with a = sqrt(kT/m): x = v/a,
// F(x) = erf(x/sqrt2) - sqrt(2/pi) x exp(-x^2/2).
double maxwell_cdf(double x) {
  return std::erf(x / std::sqrt(2.0)) - std::sqrt(2.0 / constants::pi) * x * std::exp(-0.5 * x * x);
}

TEST(Sampling, MaxwellSpeedMeanAndRms) {
  const double T = 1000.0, m = sphere_mass(1e-5, 2.25);
  const double a = std::sqrt(constants::k_boltzmann * T / m);
  Rng rng({2024, 5});
  std::vector<double> v(n_draws);
  double s1 = 0, s2 = 0;
  for (auto& x : v) {
    x = maxwell_speed(rng, T, m);
    s1 += x;
    s2 += x * x;
  }
  const double n = n_draws;
  const double mean = s1 / n, mean_sq = s2 / n;
  const double expected_mean = std::sqrt(8 * constants::k_boltzmann * T / (constants::pi * m));
  const double expected_msq = 3 * constants::k_boltzmann * T / m;
  // Var v = a^2 (3 - 8/pi); Var v^2 = <v^4> - <v^2>^2 = 15 a^4 - 9 a^4 = 6 a^4
  const double se_mean = a * std::sqrt(3 - 8 / constants::pi) / std::sqrt(n);
  const double se_msq = std::sqrt(6.0) * a * a / std::sqrt(n);
  EXPECT_NEAR(mean, expected_mean, 5 * se_mean);
  EXPECT_NEAR(mean_sq, expected_msq, 5 * se_msq);
  EXPECT_NEAR(std::sqrt(mean_sq), std::sqrt(expected_msq), 5 * se_msq / (2 * std::sqrt(expected_msq)));
  // SPEC: the mean is 6.1 cm/s for a 0.1 um graphite monomer at 1000 K
  EXPECT_NEAR(expected_mean, 6.1, 0.05);
  EXPECT_NEAR(mean, 6.1, 0.06);

  // Kolmogorov-Smirnov against the exact CDF; 1.95/sqrt(n) is the 0.1% level
  std::sort(v.begin(), v.end());
  double d = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double f = maxwell_cdf(v[i] / a);
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  EXPECT_LT(d, 1.95 / std::sqrt(n)) << "KS distance " << d;

  // chi-square in 40 equiprobable bins (by the CDF)
  std::vector<long> counts(40, 0);
  for (double x : v) counts[std::min<std::size_t>(39, static_cast<std::size_t>(maxwell_cdf(x / a) * 40))]++;
  EXPECT_LT(chi_square_uniform(counts, n), chi_square_limit(40));
}

TEST(Sampling, MaxwellSpeedScalesWithMassAndTemperature) {
  // same stream: v ~ sqrt(T/m) exactly
  const double m = sphere_mass(1e-5, 2.25);
  Rng a({9}), b({9}), c({9});
  for (int i = 0; i < 100; ++i) {
    const double v1 = maxwell_speed(a, 1000.0, m);
    EXPECT_NEAR(maxwell_speed(b, 4000.0, m), 2 * v1, 1e-12 * v1);
    EXPECT_NEAR(maxwell_speed(c, 1000.0, 4 * m), 0.5 * v1, 1e-12 * v1);
  }
}

TEST(Sampling, DirectionsAreIsotropic) {
  Rng rng({77});
  double sx = 0, sy = 0, sz = 0, sxx = 0, syy = 0, szz = 0, sxy = 0;
  std::vector<long> zbins(20, 0), phibins(20, 0);
  for (int i = 0; i < n_draws; ++i) {
    const Vec3 u = random_direction(rng);
    ASSERT_NEAR(norm(u), 1.0, 1e-14);
    sx += u.x, sy += u.y, sz += u.z;
    sxx += u.x * u.x, syy += u.y * u.y, szz += u.z * u.z, sxy += u.x * u.y;
    // Archimedes: each component of an isotropic unit vector is uniform on [-1, 1]
    zbins[std::min(19, static_cast<int>((u.x + 1) / 2 * 20))]++;
    const double phi = std::atan2(u.z, u.y) + constants::pi;  // azimuth about x
    phibins[std::min(19, static_cast<int>(phi / (2 * constants::pi) * 20))]++;
  }
  const double n = n_draws;
  const double se1 = std::sqrt(1.0 / 3.0 / n);        // Var u_i = 1/3
  const double se2 = std::sqrt(4.0 / 45.0 / n);       // Var u_i^2 = 1/5 - 1/9
  const double sexy = std::sqrt(1.0 / 15.0 / n);      // Var u_x u_y = <x^2 y^2> = 1/15
  EXPECT_NEAR(sx / n, 0.0, 5 * se1);
  EXPECT_NEAR(sy / n, 0.0, 5 * se1);
  EXPECT_NEAR(sz / n, 0.0, 5 * se1);
  EXPECT_NEAR(sxx / n, 1.0 / 3.0, 5 * se2);
  EXPECT_NEAR(syy / n, 1.0 / 3.0, 5 * se2);
  EXPECT_NEAR(szz / n, 1.0 / 3.0, 5 * se2);
  EXPECT_NEAR(sxy / n, 0.0, 5 * sexy);
  EXPECT_LT(chi_square_uniform(zbins, n), chi_square_limit(20));
  EXPECT_LT(chi_square_uniform(phibins, n), chi_square_limit(20));
}

TEST(Sampling, OffsetsAreUniformOverThePerpendicularSquare) {
  const double R = 3.7e-5;
  Rng rng({123, 4});
  const double n = n_draws;
  double s1 = 0, s2 = 0, s11 = 0, s22 = 0, s12 = 0, sd = 0, sdd = 0;
  std::vector<long> b1(20, 0), b2(20, 0), joint(100, 0);
  long outside_disc = 0;
  for (int i = 0; i < n_draws; ++i) {
    const Aim aim = random_aim(rng, R);
    ASSERT_NEAR(norm(aim.direction), 1.0, 1e-14);
    ASSERT_LT(std::abs(dot(aim.offset, aim.direction)), 1e-13 * R) << "offset not perpendicular to the direction";
    Vec3 e1, e2;
    perpendicular_basis(aim.direction, e1, e2);
    ASSERT_NEAR(dot(e1, aim.direction), 0.0, 1e-14);
    ASSERT_NEAR(dot(e2, aim.direction), 0.0, 1e-14);
    ASSERT_NEAR(dot(e1, e2), 0.0, 1e-14);
    ASSERT_NEAR(dot(cross(e1, e2), aim.direction), 1.0, 1e-13) << "basis not right-handed";
    const double a = dot(aim.offset, e1) / R, b = dot(aim.offset, e2) / R;
    ASSERT_LE(std::abs(a), 1.0);
    ASSERT_LE(std::abs(b), 1.0);
    s1 += a, s2 += b, s11 += a * a, s22 += b * b, s12 += a * b;
    // direction-independence of the offset: its component along a fixed lab axis
    const double d = aim.offset.z / R;
    sd += d, sdd += d * d;
    const int i1 = std::min(19, static_cast<int>((a + 1) / 2 * 20));
    const int i2 = std::min(19, static_cast<int>((b + 1) / 2 * 20));
    b1[i1]++, b2[i2]++;
    joint[(i1 / 2) * 10 + i2 / 2]++;
    if (a * a + b * b > 1) ++outside_disc;
  }
  // uniform on [-1, 1]: mean 0 (Var 1/3), <a^2> = 1/3 (Var 4/45), <ab> = 0 (Var 1/9)
  const double se1 = std::sqrt(1.0 / 3.0 / n), se2 = std::sqrt(4.0 / 45.0 / n), se12 = std::sqrt(1.0 / 9.0 / n);
  EXPECT_NEAR(s1 / n, 0.0, 5 * se1);
  EXPECT_NEAR(s2 / n, 0.0, 5 * se1);
  EXPECT_NEAR(s11 / n, 1.0 / 3.0, 5 * se2) << "variance is not R^2/3";
  EXPECT_NEAR(s22 / n, 1.0 / 3.0, 5 * se2) << "variance is not R^2/3";
  EXPECT_NEAR(s12 / n, 0.0, 5 * se12);
  EXPECT_LT(chi_square_uniform(b1, n), chi_square_limit(20));
  EXPECT_LT(chi_square_uniform(b2, n), chi_square_limit(20));
  EXPECT_LT(chi_square_uniform(joint, n), chi_square_limit(100)) << "not uniform over the square";
  // the corners of the square (outside the inscribed disc) hold 1 - pi/4 of the draws
  const double p = 1 - constants::pi / 4;
  EXPECT_NEAR(outside_disc / n, p, 5 * std::sqrt(p * (1 - p) / n));
  // averaged over isotropic directions, a lab component has <d^2> = (2/3)(1/3) = 2/9
  EXPECT_NEAR(sd / n, 0.0, 5 * std::sqrt(2.0 / 9.0 / n));
  EXPECT_NEAR(sdd / n, 2.0 / 9.0, 0.01);
}

TEST(Sampling, ZeroTargetRadiusMeansZeroOffset) {
  Rng rng({5});
  for (int i = 0; i < 100; ++i) EXPECT_EQ(norm(random_aim(rng, 0.0).offset), 0.0);
}

// Haar measure: a fixed vector rotated by a uniform rotation is isotropic, and
// the rotation matrix entries have mean 0 and <R_ij^2> = 1/3.
TEST(Sampling, RandomRotationsAreUniform) {
  Rng rng({31});
  const double n = 50000;
  std::array<double, 9> s{}, ss{};
  for (int i = 0; i < 50000; ++i) {
    const Quat q = random_rotation(rng);
    ASSERT_NEAR(q.w * q.w + norm2(q.v), 1.0, 1e-14);
    const Mat3 m = to_matrix(q);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        s[3 * r + c] += m(r, c);
        ss[3 * r + c] += m(r, c) * m(r, c);
      }
  }
  const double se1 = std::sqrt(1.0 / 3.0 / n), se2 = std::sqrt(4.0 / 45.0 / n);
  for (int k = 0; k < 9; ++k) {
    EXPECT_NEAR(s[k] / n, 0.0, 5 * se1) << "entry " << k;
    EXPECT_NEAR(ss[k] / n, 1.0 / 3.0, 5 * se2) << "entry " << k;
  }
}

// The first two moments of the entries do not pin the Haar measure (the 24
// rotations of a cube match them exactly): its rotation angle theta in [0, pi]
// has the density (1 - cos theta) / pi, CDF (theta - sin theta) / pi;
// Kolmogorov-Smirnov against it (1.95 / sqrt(n): the 0.1% level), and
// Archimedes for the rotation axis, whose x component is uniform on [-1, 1].
TEST(Sampling, RandomRotationAnglesAndAxesFollowTheHaarMeasure) {
  Rng rng({32});
  std::vector<double> theta(n_draws);
  std::vector<long> axis_x(20, 0);
  for (auto& t : theta) {
    const Quat q = random_rotation(rng);
    t = 2.0 * std::acos(std::min(1.0, std::abs(q.w)));
    const Vec3 axis = q.v / norm(q.v);
    axis_x[std::min(19, static_cast<int>((axis.x + 1) / 2 * 20))]++;
  }
  std::sort(theta.begin(), theta.end());
  const double n = n_draws;
  double d = 0;
  for (std::size_t i = 0; i < theta.size(); ++i) {
    const double f = (theta[i] - std::sin(theta[i])) / constants::pi;
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  EXPECT_LT(d, 1.95 / std::sqrt(n)) << "KS distance of the rotation angle " << d;
  EXPECT_LT(chi_square_uniform(axis_x, n), chi_square_limit(20));
}

// Lognormal radii (SPEC section 1): ln r ~ Normal(mu, sigma) with mu = ln r0 -
// 1.5 sigma^2, so that <r^3>^(1/3) = r0 (0.1 um, sigma 0.2: median
// r0 exp(-0.06) = 0.0942 um, mean r0 exp(-0.04) = 0.0961 um). A location off
// by sigma^2 (ln r0 - 0.5 sigma^2, say) moves the mean of ln r by ~90
// standard errors here.
TEST(Sampling, LognormalRadiiHaveTheCubicMeanR0) {
  MonomerRadii radii;  // the defaults: lognormal, r0 = 1e-5 cm, sigma = 0.2
  ASSERT_EQ(radii.kind, MonomerRadii::Kind::lognormal);
  const double r0 = radii.r0, sigma = radii.sigma, mu = std::log(r0) - 1.5 * sigma * sigma;
  Rng rng({2025, 1});
  std::vector<double> z(n_draws);  // (ln r - mu) / sigma, standard normal if right
  double s_ln = 0, s_ln2 = 0, s_r = 0, s_r3 = 0;
  for (auto& x : z) {
    const double r = radii.draw(rng);
    ASSERT_GT(r, 0.0);
    const double l = std::log(r);
    s_ln += l, s_ln2 += l * l, s_r += r, s_r3 += r * r * r;
    x = (l - mu) / sigma;
  }
  const double n = n_draws;
  const double mean_ln = s_ln / n, var_ln = s_ln2 / n - mean_ln * mean_ln;
  EXPECT_NEAR(mean_ln, mu, 5 * sigma / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(var_ln), sigma, 5 * sigma / std::sqrt(2 * n));
  // moments of a lognormal: <r^k> = exp(k mu + k^2 sigma^2 / 2)
  auto moment = [&](double k) { return std::exp(k * mu + 0.5 * k * k * sigma * sigma); };
  EXPECT_NEAR(moment(3), r0 * r0 * r0, 1e-12 * r0 * r0 * r0);  // the definition of mu
  const double se_r3 = std::sqrt((moment(6) - moment(3) * moment(3)) / n);
  EXPECT_NEAR(s_r3 / n, r0 * r0 * r0, 5 * se_r3);
  const double se_r = std::sqrt((moment(2) - moment(1) * moment(1)) / n);
  EXPECT_NEAR(s_r / n, r0 * std::exp(-sigma * sigma), 5 * se_r);  // 0.0961 um
  // Kolmogorov-Smirnov of the standardised ln r against the normal CDF
  std::sort(z.begin(), z.end());
  double d = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double f = 0.5 * std::erfc(-z[i] / std::sqrt(2.0));
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  EXPECT_LT(d, 1.95 / std::sqrt(n)) << "KS distance of ln r " << d;
  // constant radii are r0 exactly
  radii.kind = MonomerRadii::Kind::constant;
  for (int i = 0; i < 10; ++i) EXPECT_EQ(radii.draw(rng), r0);
}

}  // namespace
}  // namespace dustagg
