// Fractal dimension on shapes of known dimension, over the scale range of
// fractal_dimension.hpp (box sizes L 2^(-k/2) from the aggregate size L down
// to the monomer radius; mass-radius from 4 r to R_g).
//
// Expected values and tolerances. Box counting sees the monomers' thickness
// at the smallest sizes (a chain of spheres is a tube 2r thick, which fills
// 2 x 2 boxes of side r instead of 1), which raises D for a line or a sheet,
// and boxes straddling the surface of a compact block lower it. Measured:
// chain 1000 -> 1.068 (any orientation), sheet 64 x 64 -> 2.045, rotated
// 64 x 40 sheet -> 1.993, cube 16^3 -> 2.896, mass-radius 1.002 / 2.038 /
// 3.046. Tolerances: +-0.1 for the chain and sheets, 0.15 for the cube by
// box counting (its largest boxes, L/eps = 1, 1.41, 2, hold 1, 8, 8 boxes:
// the quantisation of a cube into few boxes), +-0.08 for mass-radius.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "core/rng.hpp"
#include "metrics/aggregate_metrics.hpp"
#include "metrics/fractal_dimension.hpp"
#include "test_shapes.hpp"

using namespace dustagg;
using namespace dustagg::metrics;

namespace {
StructureMetrics df(const test_shapes::Spheres& s) {
  MetricsOptions o;
  o.cross_section = false;
  return compute_metrics(s.x, s.r, o);
}
test_shapes::Spheres slab(int a, int b, int c) {
  test_shapes::Spheres s;
  for (int i = 0; i < a; ++i)
    for (int j = 0; j < b; ++j)
      for (int k = 0; k < c; ++k) s.add({2.0 * i, 2.0 * j, 2.0 * k});
  return s;
}
}  // namespace

TEST(FractalDimension, StraightChainIsNearOne) {
  Rng rng({21});
  const auto m = df(test_shapes::rotated(test_shapes::chain(1000), rng, {3, -2, 1}));
  EXPECT_NEAR(m.D_f_box, 1.0, 0.1);
  EXPECT_NEAR(m.D_f_mass_radius, 1.0, 0.08);
}

TEST(FractalDimension, FlatSheetIsNearTwo) {
  const auto m = df(test_shapes::sheet(64, 64));
  EXPECT_NEAR(m.D_f_box, 2.0, 0.1);
  EXPECT_NEAR(m.D_f_mass_radius, 2.0, 0.08);
  Rng rng({22});
  const auto r = df(test_shapes::rotated(slab(64, 40, 1), rng, {0.5, 0, 9}));
  EXPECT_NEAR(r.D_f_box, 2.0, 0.1);
  EXPECT_NEAR(r.D_f_mass_radius, 2.0, 0.08);
}

TEST(FractalDimension, CompactBlockIsNearThree) {
  const auto m = df(test_shapes::cubic_block(16));
  EXPECT_NEAR(m.D_f_box, 3.0, 0.15);
  EXPECT_NEAR(m.D_f_mass_radius, 3.0, 0.08);
}

TEST(FractalDimension, BallisticAggregateLiesBetweenSheetAndBlock) {
  // BPCA is compact at large N (D -> 3) but porous at N = 1000; both
  // estimators must land strictly between the sheet's and the block's.
  const auto m = df(test_shapes::ballistic_aggregate(1000, 4));
  EXPECT_GT(m.D_f_box, 2.1);
  EXPECT_LT(m.D_f_box, 2.9);
  EXPECT_GT(m.D_f_mass_radius, 2.1);
  EXPECT_LT(m.D_f_mass_radius, 3.0);
}

TEST(FractalDimension, BoxCountsOfAlignedChainAreExact) {
  // Chain of 8 unit spheres along x, L = 16: with a box grid on the
  // bounding box, boxes of side 16, 8, 4, 2 hold the chain in 1, 2, 4, 8
  // boxes (2r = 2 fits one box across), side 1 in 16 x 2 x 2 = 64.
  const auto s = test_shapes::chain(8);
  std::vector<std::string> w;
  const auto fit = box_counting_dimension(s.x, s.r, w);
  ASSERT_EQ(fit.scale.size(), 9u);  // 16 * 2^(-k/2), k = 0..8
  EXPECT_DOUBLE_EQ(fit.measure[0], 1);
  EXPECT_DOUBLE_EQ(fit.measure[2], 2);
  EXPECT_DOUBLE_EQ(fit.measure[4], 4);
  EXPECT_DOUBLE_EQ(fit.measure[6], 8);
  EXPECT_DOUBLE_EQ(fit.measure[8], 64);
  EXPECT_TRUE(w.empty());
}

TEST(FractalDimension, LeastSquaresSlope) {
  const std::vector<double> x{0, 1, 2, 3}, y{1, 3.5, 6, 8.5};
  EXPECT_DOUBLE_EQ(least_squares_slope(x, y), 2.5);
  EXPECT_TRUE(std::isnan(least_squares_slope(std::vector<double>{1}, std::vector<double>{2})));
}

TEST(FractalDimension, CountIsMinimumOverTheEightGridOrigins) {
  // fractal_dimension.hpp: N(eps) = min over origins lo - eps + {0, eps/2}^3.
  // Recompute that minimum with occupied_boxes and check that the shifted
  // origins matter (some size where the aligned grid alone needs more boxes).
  const auto s = test_shapes::ballistic_aggregate(200, 9);
  std::vector<std::string> w;
  const auto fit = box_counting_dimension(s.x, s.r, w);
  ASSERT_GE(fit.scale.size(), 7u);
  Vec3 lo{1e300, 1e300, 1e300};
  for (std::size_t i = 0; i < s.x.size(); ++i)
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], s.x[i][d] - s.r[i]);
  bool shift_helped = false;
  for (std::size_t k = 0; k < fit.scale.size(); ++k) {
    const double eps = fit.scale[k];
    std::size_t best = SIZE_MAX, aligned = 0;
    for (int m = 0; m < 8; ++m) {
      const Vec3 o = lo - Vec3{eps, eps, eps} +
                     Vec3{(m & 1) ? eps / 2 : 0.0, (m & 2) ? eps / 2 : 0.0, (m & 4) ? eps / 2 : 0.0};
      const std::size_t n = occupied_boxes(s.x, s.r, eps, o);
      best = std::min(best, n);
      if (m == 0) aligned = n;
    }
    EXPECT_EQ(fit.measure[k], static_cast<double>(best)) << "eps = " << eps;
    shift_helped = shift_helped || best < aligned;
  }
  EXPECT_TRUE(shift_helped);
}
