// Union-of-discs area (exact geometry) and the orientation average.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "core/rng.hpp"
#include "metrics/cross_section.hpp"
#include "test_shapes.hpp"

using namespace dustagg;
using namespace dustagg::metrics;

namespace {
const double pi = constants::pi;

// Area of the lens where two discs of radii a, b at distance d overlap
// (standard circle-circle intersection formula).
double lens(double a, double b, double d) {
  return a * a * std::acos((d * d + a * a - b * b) / (2 * d * a)) +
         b * b * std::acos((d * d + b * b - a * a) / (2 * d * b)) -
         0.5 * std::sqrt((-d + a + b) * (d + a - b) * (d - a + b) * (d + a + b));
}

// Midpoint-rule raster of the union on an n x n grid over its bounding box:
// an independent (slow, approximate) reference.
double raster_area(const std::vector<Disc>& discs, int n) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const Disc& d : discs) {
    x0 = std::min(x0, d.x - d.r);
    x1 = std::max(x1, d.x + d.r);
    y0 = std::min(y0, d.y - d.r);
    y1 = std::max(y1, d.y + d.r);
  }
  const double hx = (x1 - x0) / n, hy = (y1 - y0) / n;
  long inside = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double px = x0 + (i + 0.5) * hx, py = y0 + (j + 0.5) * hy;
      for (const Disc& d : discs)
        if ((px - d.x) * (px - d.x) + (py - d.y) * (py - d.y) < d.r * d.r) {
          ++inside;
          break;
        }
    }
  return static_cast<double>(inside) * hx * hy;
}
}  // namespace

TEST(UnionArea, OneDiscAndDisjointDiscs) {
  EXPECT_NEAR(union_area(std::vector<Disc>{{3, -2, 1.5}}), pi * 2.25, 1e-13);
  // Externally tangent and far apart: no overlap, areas add.
  EXPECT_NEAR(union_area(std::vector<Disc>{{0, 0, 1}, {2, 0, 1}, {10, 10, 0.5}}), pi * 2.25, 1e-12);
}

TEST(UnionArea, TwoOverlappingDiscsMatchLensFormula) {
  for (double d : {0.35, 0.5, 1.0, 1.4, 1.69}) {  // proper overlaps: 0.3 < d < 1.7
    const double expected = pi * (1.0 + 0.49) - lens(1.0, 0.7, d);
    EXPECT_NEAR(union_area(std::vector<Disc>{{0, 0, 1}, {d * std::cos(1.0), d * std::sin(1.0), 0.7}}), expected, 1e-12)
        << "d = " << d;
  }
}

TEST(UnionArea, ContainedAndIdenticalDiscs) {
  // A disc inside another adds nothing; identical discs count once.
  EXPECT_NEAR(union_area(std::vector<Disc>{{0, 0, 2}, {0.5, 0.3, 1}}), 4 * pi, 1e-12);
  EXPECT_NEAR(union_area(std::vector<Disc>{{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}), pi, 1e-12);
  // Internally tangent (d = R - r).
  EXPECT_NEAR(union_area(std::vector<Disc>{{0, 0, 2}, {1, 0, 1}}), 4 * pi, 1e-12);
}

TEST(UnionArea, RingWithHoleMatchesRaster) {
  // 12 unit discs on a circle of radius 3: neighbours overlap (spacing
  // 2*3*sin(15 deg) = 1.55 < 2), enclosing a hole that must not be counted.
  std::vector<Disc> ring;
  for (int k = 0; k < 12; ++k) ring.push_back({3 * std::cos(k * pi / 6), 3 * std::sin(k * pi / 6), 1.0});
  // Exact: 12 discs minus 12 lenses (only neighbours overlap: next-nearest are
  // 3.0 apart).
  const double exact = 12 * pi - 12 * lens(1, 1, 6 * std::sin(pi / 12));
  EXPECT_NEAR(union_area(ring), exact, 1e-11);
  // Independent raster check (error ~ perimeter x pixel, ~1e-3 here).
  EXPECT_NEAR(union_area(ring), raster_area(ring, 1500), 1e-2);
}

TEST(UnionArea, RandomDiscsMatchRaster) {
  Rng rng({77});
  std::vector<Disc> discs;
  for (int k = 0; k < 40; ++k) discs.push_back({rng.uniform(0, 8), rng.uniform(0, 8), rng.uniform(0.3, 1.5)});
  const double exact = union_area(discs);
  const double raster = raster_area(discs, 1500);
  // Raster error ~ (perimeter ~ 100) x (pixel 5e-3) / 2 ~ 0.2 at worst, but
  // cancels to ~1e-3 on average; bound 0.02 of an area ~ 55.
  EXPECT_NEAR(exact, raster, 0.02);
  // Invariant under a rigid motion of the plane.
  std::vector<Disc> moved = discs;
  const double c = std::cos(0.7), s = std::sin(0.7);
  for (Disc& d : moved) d = {c * d.x - s * d.y + 100.0, s * d.x + c * d.y - 50.0, d.r};
  EXPECT_NEAR(union_area(moved), exact, 1e-9 * exact);
}

TEST(CrossSection, FibonacciDirectionsAreUnitAndBalanced) {
  const auto dirs = fibonacci_directions(200);
  ASSERT_EQ(dirs.size(), 200u);
  Vec3 sum;
  double zz = 0.0;
  for (const Vec3& d : dirs) {
    EXPECT_NEAR(norm(d), 1.0, 1e-14);
    sum += d;
    zz += d.z * d.z;
  }
  // Isotropic: mean vector ~ 0 and <z^2> ~ 1/3.
  EXPECT_LT(norm(sum) / 200.0, 1e-2);
  EXPECT_NEAR(zz / 200.0, 1.0 / 3.0, 1e-3);
}

TEST(CrossSection, DimerQuadratureErrorOverRandomOrientations) {
  // Stated accuracy of the default 200 directions: relative error of <A>
  // <= 1.8e-4 (measured maximum over 20 random orientations); bound 3e-4.
  const double exact = pi + 8.0 / 3.0;
  Rng rng({7});
  const std::vector<double> r{1, 1};
  double worst = 0.0;
  for (int t = 0; t < 20; ++t) {
    Vec3 u{rng.normal(), rng.normal(), rng.normal()};
    u /= norm(u);
    const std::vector<Vec3> x{-1.0 * u, u};
    worst = std::max(worst, std::abs(mean_projected_area(x, r, kDefaultCrossSectionDirections) / exact - 1.0));
  }
  EXPECT_LT(worst, 3e-4);
  EXPECT_GT(worst, 0.0);  // the quadrature is not exact: the test measures something
}

TEST(CrossSection, SphereIsExactInEveryDirection) {
  const std::vector<Vec3> x{{5, -3, 2}};
  const std::vector<double> r{2.5};
  for (const Vec3& d : fibonacci_directions(17)) EXPECT_NEAR(projected_area(x, r, d), pi * 6.25, 1e-12);
}

TEST(CrossSection, CompactClusterHidesInnerSpheres) {
  // Sphere-symmetric 7-sphere octahedron: along +-z the projection is a
  // plus-shaped union of 5 discs (the +-z spheres hide behind the centre):
  // 5 pi - 4 lenses of unit discs 2 apart (tangent: zero lens) = 5 pi.
  const auto s = test_shapes::octahedron_with_centre();
  EXPECT_NEAR(projected_area(s.x, s.r, {0, 0, 1}), 5 * pi, 1e-12);
}
