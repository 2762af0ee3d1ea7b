// Inertia, equivalent ellipsoid, gyration porosity, asymmetry and stretch on
// shapes with closed-form or symmetry-fixed answers.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "core/rng.hpp"
#include "metrics/aggregate_metrics.hpp"
#include "metrics/inertia.hpp"
#include "test_shapes.hpp"

using namespace dustagg;
using namespace dustagg::metrics;

namespace {
MetricsOptions fast(InertiaConvention c = InertiaConvention::solid) {
  MetricsOptions o;
  o.convention = c;
  o.cross_section = false;
  o.fractal_dimension = false;
  return o;
}
}  // namespace

// n^3 simple-cubic block, spacing 2, r = 1. Per axis the centres have
// variance 4 (n^2 - 1)/12, so the point-mass moment is I = M (2/3)(n^2 - 1)
// and the solid one adds 0.4 M; with a_eff^2 = n^2:
//   alpha = (5/3)(1 - 1/n^2) + 1/n^2 (solid),  all three equal,
// so a = b = c = a_eff sqrt(alpha), P_abc = P_KBM = 1 - alpha^(-3/2),
// A = S = 1. Large-n limit 1 - (3/5)^(3/2) = 0.53524, NOT the packing
// porosity 1 - pi/6 = 0.47640: a cube's equivalent sphere (same moment) has
// radius sqrt(5/12) L, volume 1.127 L^3, larger than the cube.
TEST(CompactPacking, CubicBlockMatchesClosedForm) {
  for (int n : {4, 10, 16}) {
    const auto s = test_shapes::cubic_block(n);
    const auto m = compute_metrics(s.x, s.r, fast());
    const double alpha = 5.0 / 3.0 * (1.0 - 1.0 / (n * n)) + 1.0 / (n * n);
    for (double a : m.alpha) EXPECT_NEAR(a, alpha, 1e-9) << n;
    EXPECT_NEAR(m.P_abc, 1.0 - std::pow(alpha, -1.5), 1e-9) << n;
    EXPECT_NEAR(m.P_KBM, 1.0 - std::pow(alpha, -1.5), 1e-9) << n;
    EXPECT_NEAR(m.asymmetry, 1.0, 1e-9);
    EXPECT_NEAR(m.stretch, 1.0, 1e-9);
  }
}

// A ball-shaped cut of the simple-cubic lattice (centres within R = 20 of a
// lattice point, 4169 spheres) approaches the packing's porosity
// 1 - pi/6 = 0.476401: for a uniform ball R_KBM equals its radius and the
// equivalent ellipsoid is the ball. Measured: solid 0.47856, point-mass
// 0.47660. Deviations: the solid self term (alpha shifts by ~N^(-2/3), so P
// by ~1.5 (1-P) N^(-2/3) = 0.003) and the ragged surface (O(1/R)).
// Tolerance 0.004 (solid) and 0.001 (point mass); R = 10 (515 spheres) is
// measured 0.48522 solid, outside the solid tolerance of the large ball.
TEST(CompactPacking, LatticeBallApproachesPackingPorosity) {
  const double porosity = 1.0 - constants::pi / 6.0;
  const auto s = test_shapes::lattice_ball(20.0);
  const auto m = compute_metrics(s.x, s.r, fast());
  EXPECT_NEAR(m.P_KBM, porosity, 0.004);
  EXPECT_NEAR(m.P_abc, porosity, 0.004);
  const auto p = compute_metrics(s.x, s.r, fast(InertiaConvention::point_mass));
  EXPECT_NEAR(p.P_KBM, porosity, 0.001);
  EXPECT_NEAR(p.P_abc, porosity, 0.001);
  const auto small = test_shapes::lattice_ball(10.0);
  EXPECT_GT(std::abs(compute_metrics(small.x, small.r, fast()).P_KBM - porosity), 0.004);
}

// Clusters with cubic symmetry have an isotropic inertia tensor, so
// alpha1 = alpha2 = alpha3 and A = S = 1 exactly (in both conventions).
TEST(Shape, SphereSymmetricClustersHaveAEqualsSEqualsOne) {
  const test_shapes::Spheres shapes[] = {test_shapes::chain(1), test_shapes::octahedron_with_centre(),
                                         test_shapes::cube_of_8(), test_shapes::cubic_block(3)};
  for (const auto& s : shapes)
    for (auto conv : {InertiaConvention::solid, InertiaConvention::point_mass}) {
      if (s.x.size() == 1 && conv == InertiaConvention::point_mass) continue;  // undefined, see degenerate tests
      const auto m = compute_metrics(s.x, s.r, fast(conv));
      EXPECT_NEAR(m.asymmetry, 1.0, 1e-9) << s.x.size();
      EXPECT_NEAR(m.stretch, 1.0, 1e-9) << s.x.size();
      EXPECT_NEAR(m.alpha[0], m.alpha[2], 1e-9);
    }
  // Octahedron + centre, solid, by hand: about the z axis the 4 spheres on
  // +-x, +-y (distance 2) give 4 * 4 m = 16 m, the 3 on the axis nothing;
  // self terms 7 * 0.4 m = 2.8 m; 0.4 M a_eff^2 = 0.4 * 7 m * 7^(2/3):
  // alpha = 18.8 / (2.8 * 49^(1/3)) for each axis.
  const auto o = test_shapes::octahedron_with_centre();
  const auto m = compute_metrics(o.x, o.r, fast());
  EXPECT_NEAR(m.alpha[0], 18.8 / (2.8 * std::cbrt(49.0)), 1e-12);
}

TEST(Shape, ProlateAndOblateStretch) {
  // A chain is prolate (S > 1); a flat 10 x 10 sheet is oblate:
  // 1/sqrt2 < S < 1 (SPEC section 7).
  const auto c = test_shapes::chain(10);
  EXPECT_GT(compute_metrics(c.x, c.r, fast()).stretch, 1.0);
  const auto sh = test_shapes::sheet(10, 10);
  const double S = compute_metrics(sh.x, sh.r, fast()).stretch;
  EXPECT_LT(S, 1.0);
  EXPECT_GT(S, 1.0 / std::sqrt(2.0));
}

TEST(Draine, ConstraintThresholdAndMargin) {
  // Dimer: A = sqrt3.5 = 1.870829, P_abc = 1 - 2/sqrt6 -> 1 - P = 0.816497,
  // threshold 1 + 0.49 / 0.816497^(4/3) = 1.642085; margin 0.228744.
  const auto d = test_shapes::chain(2);
  const auto m = compute_metrics(d.x, d.r, fast());
  const double thr = 1.0 + 0.49 / std::pow(2.0 / std::sqrt(6.0), 4.0 / 3.0);
  EXPECT_NEAR(m.draine_threshold, thr, 1e-12);
  EXPECT_NEAR(m.draine_margin, std::sqrt(3.5) - thr, 1e-12);
  EXPECT_TRUE(m.draine_satisfied);
  // A single sphere: A = 1 < 1.49 = threshold at P = 0: not satisfied.
  const auto one = test_shapes::chain(1);
  const auto s = compute_metrics(one.x, one.r, fast());
  EXPECT_NEAR(s.draine_threshold, 1.49, 1e-12);
  EXPECT_FALSE(s.draine_satisfied);
  EXPECT_NEAR(s.draine_margin, -0.49, 1e-12);
}

// Every metric is a property of the shape: a random rotation plus a large
// translation must not change it. Geometric metrics are computed in the
// principal frame, so they are invariant up to round-off (the BPCA
// aggregate's moments are distinct). Tolerances: 1e-9 relative for the
// inertia-based values and the cross-section (same directions relative to
// the body), 1e-6 for D_f (box edges could in principle flip on round-off).
TEST(Invariance, RotationAndTranslation) {
  const auto s = test_shapes::ballistic_aggregate(400, 3);
  MetricsOptions opt;
  opt.cross_section_directions = 40;
  const auto ref = compute_metrics(s.x, s.r, opt);
  ASSERT_TRUE(ref.warnings.empty());  // every value defined: the comparison below is meaningful
  ASSERT_TRUE(std::isfinite(ref.D_f_mass_radius));
  Rng rng({99});
  for (int t = 0; t < 3; ++t) {
    const auto moved = test_shapes::rotated(s, rng, {1e3 * rng.normal(), -50.0, 7e2});
    const auto m = compute_metrics(moved.x, moved.r, opt);
    const auto a = metrics_table(ref), b = metrics_table(m);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      const std::string_view name = a[k].name;
      if (name.starts_with("com_")) continue;  // the centre of mass does move
      const double tol = name.starts_with("D_f") ? 1e-6 : 1e-9 * std::max(1.0, std::abs(a[k].value));
      EXPECT_NEAR(a[k].value, b[k].value, tol) << name;
    }
  }
}

// The solid self term is 0.4 sum m r^2 = alpha-units of r^2 / a_eff^2 =
// N^(-2/3) for equal spheres: the conventions differ by O(N^(-2/3)).
// Measured |P_abc(solid) - P_abc(point mass)| for BPCA aggregates: N = 20
// -> ~0.06, 200 -> ~0.006, 1000 -> ~0.002 (bound below: 2.5 (1-P) N^(-2/3)
// with the factor 1.5 of the derivative and a margin).
TEST(Convention, PointMassAndSolidConvergeForLargeAggregates) {
  double previous = 1.0;
  for (int n : {20, 200, 1000}) {
    const auto s = test_shapes::ballistic_aggregate(n, 5);
    const auto a = compute_metrics(s.x, s.r, fast());
    const auto b = compute_metrics(s.x, s.r, fast(InertiaConvention::point_mass));
    const double diff = std::abs(a.P_abc - b.P_abc);
    const double bound = 2.5 * (1.0 - b.P_abc) * std::pow(n, -2.0 / 3.0);
    EXPECT_LT(diff, bound) << n;
    EXPECT_LT(diff, previous) << n;
    EXPECT_LT(std::abs(a.P_KBM - b.P_KBM), bound) << n;
    previous = diff;
  }
}

TEST(Inertia, DensityScalesMassNotShape) {
  const auto s = test_shapes::ballistic_aggregate(50, 8);
  MetricsOptions o1 = fast(), o2 = fast();
  o2.density = 1.0;
  const auto a = compute_metrics(s.x, s.r, o1);
  const auto b = compute_metrics(s.x, s.r, o2);
  // m_i = 4/3 pi rho r_i^3: 50 unit spheres at 2.25 g/cm^3.
  EXPECT_NEAR(a.mass, 50 * 4.0 / 3.0 * constants::pi * 2.25, 1e-9);
  EXPECT_NEAR(a.mass / b.mass, 2.25, 1e-12);
  EXPECT_NEAR(a.moments[0] / b.moments[0], 2.25, 1e-12);
  EXPECT_NEAR(a.P_abc, b.P_abc, 1e-14);
}

TEST(Inertia, UnequalSpheresAreMassWeighted) {
  // Radii 1 and 2 touching (centres 3 apart): masses 1 : 8, centre of mass
  // at 8*3/9 = 8/3 from the small one. Point-mass I_perp = mu d^2 with
  // mu = 8/9 (in units of the small mass): 8; solid adds 0.4 (1 + 8*4) = 13.2.
  const std::vector<Vec3> x{{0, 0, 0}, {3, 0, 0}};
  const std::vector<double> r{1, 2};
  const double m1 = 4.0 / 3.0 * constants::pi * 2.25;
  const auto mp = mass_properties(x, r, 2.25, InertiaConvention::solid);
  EXPECT_NEAR(mp.centre_of_mass.x, 8.0 / 3.0, 1e-12);
  EXPECT_NEAR(mp.moments[0], m1 * (8.0 + 13.2), 1e-9);
  EXPECT_NEAR(mp.moments[2], m1 * 13.2, 1e-9);
  EXPECT_NEAR(mp.a_eff, std::cbrt(9.0), 1e-12);
}
