// Degenerate shapes: values the solid convention defines, NaN + a warning
// where a quantity is undefined, never a silent garbage number.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "metrics/aggregate_metrics.hpp"
#include "test_shapes.hpp"

using namespace dustagg;
using namespace dustagg::metrics;

namespace {
MetricsOptions opts(InertiaConvention c) {
  MetricsOptions o;
  o.convention = c;
  o.cross_section_directions = 50;
  return o;
}
bool has_warning(const StructureMetrics& m, const std::string& word) {
  for (const auto& w : m.warnings)
    if (w.find(word) != std::string::npos) return true;
  return false;
}
// No value is +-inf, and every NaN comes with at least one warning.
void expect_no_garbage(const StructureMetrics& m) {
  bool any_nan = false;
  for (const auto& v : metrics_table(m)) {
    EXPECT_FALSE(std::isinf(v.value)) << v.name;
    any_nan = any_nan || std::isnan(v.value);
  }
  if (any_nan) {
    EXPECT_FALSE(m.warnings.empty());
  }
}
}  // namespace

TEST(Degenerate, SolidConventionDefinesSmallAndFlatSets) {
  // Solid: each sphere's own moment keeps every ellipsoid axis > 0, so
  // P_abc, A and S exist for one or two spheres, collinear and coplanar sets.
  const test_shapes::Spheres shapes[] = {test_shapes::chain(1), test_shapes::chain(2), test_shapes::chain(5),
                                         test_shapes::sheet(4, 3)};
  for (const auto& s : shapes) {
    const auto m = compute_metrics(s.x, s.r, opts(InertiaConvention::solid));
    EXPECT_TRUE(std::isfinite(m.P_abc)) << s.x.size();
    EXPECT_TRUE(std::isfinite(m.P_KBM));
    EXPECT_TRUE(std::isfinite(m.asymmetry));
    EXPECT_TRUE(std::isfinite(m.stretch));
    EXPECT_TRUE(std::isfinite(m.P_gcs));
    EXPECT_GT(m.c, 0.0);
    EXPECT_FALSE(has_warning(m, "P_abc"));
    expect_no_garbage(m);
  }
}

TEST(Degenerate, PointMassSingleSphere) {
  // All moments 0: no ellipsoid, no gyration radius.
  const auto s = test_shapes::chain(1);
  const auto m = compute_metrics(s.x, s.r, opts(InertiaConvention::point_mass));
  EXPECT_TRUE(std::isnan(m.P_abc));
  EXPECT_TRUE(std::isnan(m.P_KBM));
  EXPECT_TRUE(std::isnan(m.asymmetry));
  EXPECT_TRUE(std::isnan(m.stretch));
  EXPECT_TRUE(std::isnan(m.b_over_a));
  EXPECT_FALSE(m.draine_satisfied);
  EXPECT_TRUE(has_warning(m, "P_abc"));
  EXPECT_TRUE(has_warning(m, "P_KBM"));
  // The cross-section does not depend on the convention.
  EXPECT_NEAR(m.P_gcs, 0.0, 1e-12);
  expect_no_garbage(m);
}

TEST(Degenerate, PointMassCollinearAndCoplanarSets) {
  // Point masses on a line: alpha3 = 0 and alpha1 = alpha2, so
  // c^2 = alpha2 + alpha3 - alpha1 = 0 (and b = 0); A and S divide by 0.
  // Point masses in a plane: perpendicular-axis theorem I1 = I2 + I3, so again
  // c = 0: P_abc and A undefined; S stays defined (alpha3 > 0).
  // (N <= 3 is always coplanar.)
  for (int n : {2, 3, 6}) {
    const auto s = test_shapes::chain(n);
    const auto m = compute_metrics(s.x, s.r, opts(InertiaConvention::point_mass));
    EXPECT_TRUE(std::isnan(m.P_abc)) << n;
    EXPECT_TRUE(std::isnan(m.asymmetry)) << n;
    EXPECT_TRUE(std::isnan(m.stretch)) << n;
    EXPECT_EQ(m.c, 0.0);
    EXPECT_TRUE(std::isfinite(m.P_KBM));  // R_g > 0 still
    EXPECT_TRUE(has_warning(m, "P_abc"));
    EXPECT_TRUE(has_warning(m, "stretch"));
    expect_no_garbage(m);
  }
  // A non-collinear triangle of 3 and a tilted 5 x 4 sheet (coplanar, but
  // not in a coordinate plane, so round-off leaves c^2 ~ 1e-16, not 0).
  test_shapes::Spheres tri;
  tri.add({0, 0, 0});
  tri.add({2, 0, 0});
  tri.add({1, std::sqrt(3.0), 0});
  Rng rng({3});
  const test_shapes::Spheres flat[] = {tri, test_shapes::rotated(test_shapes::sheet(5, 4), rng, {1, 2, 3})};
  for (const auto& s : flat) {
    const auto m = compute_metrics(s.x, s.r, opts(InertiaConvention::point_mass));
    EXPECT_TRUE(std::isnan(m.P_abc)) << s.x.size();
    EXPECT_TRUE(std::isnan(m.asymmetry));
    EXPECT_TRUE(std::isfinite(m.stretch));
    EXPECT_TRUE(std::isfinite(m.b_over_a));
    EXPECT_EQ(m.c, 0.0);
    EXPECT_TRUE(has_warning(m, "P_abc"));
    expect_no_garbage(m);
  }
  // A 3-D point-mass set (a tetrahedron) is fine.
  test_shapes::Spheres tet = tri;
  tet.add({1, 1 / std::sqrt(3.0), std::sqrt(8.0 / 3.0)});
  const auto m = compute_metrics(tet.x, tet.r, opts(InertiaConvention::point_mass));
  EXPECT_TRUE(std::isfinite(m.P_abc));
  EXPECT_NEAR(m.asymmetry, 1.0, 1e-9);  // regular tetrahedron: isotropic tensor
}

TEST(Degenerate, TooSmallForFractalDimension) {
  // Fewer than 3 octaves of box sizes (L < 8 r_min) or R_g < 8 r: NaN + warning.
  const auto s = test_shapes::chain(3);
  const auto m = compute_metrics(s.x, s.r, opts(InertiaConvention::solid));
  EXPECT_TRUE(std::isnan(m.D_f_box));
  EXPECT_TRUE(std::isnan(m.D_f_mass_radius));
  EXPECT_TRUE(has_warning(m, "box-counting"));
  EXPECT_TRUE(has_warning(m, "mass-radius"));
  expect_no_garbage(m);
}

TEST(Degenerate, SwitchedOffQuantitiesAreNaNWithoutWarnings) {
  const auto s = test_shapes::chain(2);
  MetricsOptions o;
  o.cross_section = false;
  o.fractal_dimension = false;
  const auto m = compute_metrics(s.x, s.r, o);
  EXPECT_TRUE(std::isnan(m.P_gcs));
  EXPECT_TRUE(std::isnan(m.D_f_box));
  EXPECT_TRUE(m.warnings.empty());
}

TEST(Degenerate, InvalidInputThrows) {
  const std::vector<Vec3> one{{0, 0, 0}};
  EXPECT_THROW(compute_metrics({}, {}), std::invalid_argument);
  EXPECT_THROW(compute_metrics(one, {1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(compute_metrics(one, {0.0}), std::invalid_argument);
  EXPECT_THROW(compute_metrics(one, {-1.0}), std::invalid_argument);
  EXPECT_THROW(compute_metrics(one, {std::nan("")}), std::invalid_argument);
  EXPECT_THROW(compute_metrics({{std::nan(""), 0, 0}}, {1.0}), std::invalid_argument);
  MetricsOptions o;
  o.density = 0.0;
  EXPECT_THROW(compute_metrics(one, {1.0}, o), std::invalid_argument);
  o = {};
  o.cross_section_directions = 0;
  EXPECT_THROW(compute_metrics(one, {1.0}, o), std::invalid_argument);
}

TEST(MetricsTable, NamesAreUniqueAndCoverTheStruct) {
  const auto s = test_shapes::chain(2);
  const auto m = compute_metrics(s.x, s.r, opts(InertiaConvention::solid));
  const auto t = metrics_table(m);
  EXPECT_EQ(t.size(), 32u);  // one entry per StructureMetrics value (centre of mass and I_k, alpha_k split)
  for (std::size_t a = 0; a < t.size(); ++a)
    for (std::size_t b = a + 1; b < t.size(); ++b) EXPECT_NE(t[a].name, t[b].name);
  const auto find = [&](std::string_view n) {
    for (const auto& v : t)
      if (v.name == n) return v.value;
    ADD_FAILURE() << "no column " << n;
    return 0.0;
  };
  EXPECT_EQ(find("N"), 2.0);
  EXPECT_EQ(find("P_abc"), m.P_abc);
  EXPECT_EQ(find("P_KBM"), m.P_KBM);
  EXPECT_EQ(find("P_gcs"), m.P_gcs);
  EXPECT_EQ(find("A"), m.asymmetry);
  EXPECT_EQ(find("S"), m.stretch);
  EXPECT_EQ(find("draine_satisfied"), 1.0);
  EXPECT_EQ(t.front().name, "N");
}
