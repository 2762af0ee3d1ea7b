// Mass properties and principal frames of body templates against hand values.
// All hand values are in units of one sphere's m = 4/3 pi rho r^3 and r^2;
// each includes every sphere's own moment 0.4 m r^2 ("self").
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rigid/body_template.hpp"
#include "rigid_fixtures.hpp"

using namespace dustagg;
using namespace dustagg::rigid;
using namespace rigid_test;

namespace {

BodyTemplate template_of(const std::vector<Sphere>& spheres) {
  std::vector<Vec3> x;
  std::vector<double> r;
  for (const auto& s : spheres) {
    x.push_back(s.x);
    r.push_back(s.r);
  }
  return make_body_template(x, r, density);
}

void expect_tensor(const Mat3& got, const Mat3& want, double scale, const char* what) {
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      EXPECT_NEAR(got(a, b), want(a, b), 1e-13 * scale) << what << " element " << a << b;
}

Mat3 diag(double a, double b, double c) { return Mat3{{a, 0, 0, 0, b, 0, 0, 0, c}}; }

// Consistency of the frame with the tensor and with the input positions.
void expect_consistent_frame(const BodyTemplate& t, const std::vector<Sphere>& spheres) {
  const Mat3 r = to_matrix(t.orientation);
  EXPECT_NEAR(determinant(r), 1.0, 1e-14) << "right-handed";
  for (int k = 0; k < 3; ++k) {
    Vec3 e{};
    e[k] = 1.0;
    EXPECT_LT(norm(rotate(t.orientation, e) - t.axes[k]), 1e-14) << "q maps e_k to axis " << k;
  }
  // R^T I R = diag(I1, I2, I3) and I1 <= I2 <= I3.
  const double scale = t.moments.z;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double rir = dot(t.axes[a], t.inertia_tensor * t.axes[b]);
      EXPECT_NEAR(rir, a == b ? t.moments[a] : 0.0, 1e-13 * scale) << "body-frame tensor " << a << b;
    }
  EXPECT_LE(t.moments.x, t.moments.y);
  EXPECT_LE(t.moments.y, t.moments.z);
  // Offsets reproduce the sphere centres.
  ASSERT_EQ(t.offsets.size(), spheres.size());
  for (std::size_t i = 0; i < spheres.size(); ++i)
    EXPECT_LT(norm(t.centre_of_mass + rotate(t.orientation, t.offsets[i]) - spheres[i].x),
              1e-14 * (norm(spheres[i].x) + r0))
        << "sphere " << i;
}

}  // namespace

// Two equal touching spheres at X +- r x: along the axis only the self terms,
// I_xx = 2 (0.4 m r^2) = 0.8 m r^2; across it 2 m r^2 + 0.8 m r^2 = 2.8 m r^2.
// Degenerate pair (2.8, 2.8): axis 1 = +x; the pair's first axis is the basis
// vector most nearly in the y-z plane, first on ties: y; so R = 1, q = 1.
TEST(BodyTemplate, DimerOfEqualSpheres) {
  const Vec3 c{3e-4, -2e-4, 1e-4};  // away from the origin: the COM pass must not cancel
  const std::vector<Sphere> s{{c - Vec3{r0, 0, 0}, r0}, {c + Vec3{r0, 0, 0}, r0}};
  const BodyTemplate t = template_of(s);
  const double m = sphere_mass(r0, density), mr2 = m * r0 * r0;
  EXPECT_NEAR(t.mass, 2 * m, 1e-15 * m);
  EXPECT_LT(norm(t.centre_of_mass - c), 1e-15 * norm(c));
  expect_tensor(t.inertia_tensor, diag(0.8 * mr2, 2.8 * mr2, 2.8 * mr2), mr2, "dimer");
  EXPECT_NEAR(t.moments.x, 0.8 * mr2, 1e-13 * mr2);
  EXPECT_NEAR(t.moments.y, 2.8 * mr2, 1e-13 * mr2);
  EXPECT_EQ(t.moments.y, t.moments.z) << "degenerate moments are made equal";
  EXPECT_NEAR(t.orientation.w, 1.0, 1e-15);
  EXPECT_LT(norm(t.orientation.v), 1e-15);
  EXPECT_LT(norm(t.offsets[0] - Vec3{-r0, 0, 0}), 1e-15 * norm(c));
  expect_consistent_frame(t, s);
}

// Equilateral triangle, side 2r: centroid-vertex distance d = 2r/sqrt(3),
// sum m d^2 = 3 m (4/3) r^2 = 4 m r^2. Perpendicular axis: 4 + 3(0.4) = 5.2;
// in-plane (three-fold symmetry makes the plane isotropic, each in-plane axis
// takes half of sum m d^2): 2 + 1.2 = 3.2 [m r^2]. Axis 3 = +z, axis 1 = x.
TEST(BodyTemplate, EquilateralTriangle) {
  const Vec3 c{1e-4, 2e-4, -5e-5};
  const auto s = triangle(c);
  const BodyTemplate t = template_of(s);
  const double m = sphere_mass(r0, density), mr2 = m * r0 * r0;
  EXPECT_NEAR(t.mass, 3 * m, 1e-15 * m);
  EXPECT_LT(norm(t.centre_of_mass - c), 1e-15 * norm(c));
  expect_tensor(t.inertia_tensor, diag(3.2 * mr2, 3.2 * mr2, 5.2 * mr2), mr2, "triangle");
  EXPECT_NEAR(t.moments.x, 3.2 * mr2, 1e-13 * mr2);
  EXPECT_EQ(t.moments.x, t.moments.y);
  EXPECT_NEAR(t.moments.z, 5.2 * mr2, 1e-13 * mr2);
  EXPECT_LT(norm(t.axes[2] - Vec3{0, 0, 1}), 1e-15);
  EXPECT_LT(norm(t.axes[0] - Vec3{1, 0, 0}), 1e-15);
  expect_consistent_frame(t, s);
}

// Regular tetrahedron, edge 2r: vertices s(1,1,1), s(1,-1,-1), s(-1,1,-1),
// s(-1,-1,1) with edge 2 sqrt(2) s = 2r; centroid distance^2 = 3 s^2 = 1.5 r^2;
// sum m d^2 = 6 m r^2. The tensor is isotropic (cubic symmetry): each moment is
// 2/3 sum m d^2 = 4 m r^2, plus 4 (0.4) = 1.6: 5.6 m r^2. R = 1.
TEST(BodyTemplate, RegularTetrahedron) {
  const double a = r0 / std::sqrt(2.0);
  const Vec3 c{-2e-4, 1e-4, 3e-4};
  const std::vector<Sphere> s{{c + a * Vec3{1, 1, 1}, r0},
                              {c + a * Vec3{1, -1, -1}, r0},
                              {c + a * Vec3{-1, 1, -1}, r0},
                              {c + a * Vec3{-1, -1, 1}, r0}};
  const BodyTemplate t = template_of(s);
  const double m = sphere_mass(r0, density), mr2 = m * r0 * r0;
  EXPECT_NEAR(t.mass, 4 * m, 1e-15 * m);
  expect_tensor(t.inertia_tensor, diag(5.6 * mr2, 5.6 * mr2, 5.6 * mr2), mr2, "tetrahedron");
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(t.moments[k], 5.6 * mr2, 1e-13 * mr2);
  EXPECT_EQ(t.moments.x, t.moments.z);
  EXPECT_EQ(t.orientation.w, 1.0);
  expect_consistent_frame(t, s);
}

// Unequal touching spheres r1 = r, r2 = 2r along a unit u: m2 = 8 m1, so the
// COM lies (r1 + r2) m2/(m1 + m2) = 3r (8/9) = 8/3 r from sphere 1's centre.
// Along u only the self terms: 0.4 (m1 r^2 + 8 m1 4 r^2) = 13.2 m1 r^2; across
// it add the reduced mass term mu L^2 = (8/9) m1 (3r)^2 = 8 m1 r^2: 21.2.
// The tensor: I = I_perp 1 - (I_perp - I_axis) u u^T; axis 1 = +u.
TEST(BodyTemplate, UnequalDimerCentreOfMass) {
  const Vec3 u = unit({1, 2, 3});
  const Vec3 x1{5e-5, 0, -1e-4};
  const std::vector<Sphere> s{{x1, r0}, {x1 + 3 * r0 * u, 2 * r0}};
  const BodyTemplate t = template_of(s);
  const double m1 = sphere_mass(r0, density), mr2 = m1 * r0 * r0;
  EXPECT_NEAR(t.mass, 9 * m1, 1e-14 * m1);
  EXPECT_LT(norm(t.centre_of_mass - (x1 + (8.0 / 3.0) * r0 * u)), 1e-14 * r0);
  Mat3 want;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) want(a, b) = (a == b ? 21.2 * mr2 : 0.0) - 8.0 * mr2 * u[a] * u[b];
  expect_tensor(t.inertia_tensor, want, mr2, "unequal dimer");
  EXPECT_NEAR(t.moments.x, 13.2 * mr2, 1e-13 * mr2);
  EXPECT_NEAR(t.moments.y, 21.2 * mr2, 1e-13 * mr2);
  EXPECT_NEAR(t.moments.z, 21.2 * mr2, 1e-13 * mr2);
  EXPECT_LT(norm(t.axes[0] - u), 1e-14);
  expect_consistent_frame(t, s);
}

// A single sphere is a body with isotropic inertia 0.4 m r^2, q = 1, offset 0.
TEST(BodyTemplate, SingleSphere) {
  const Vec3 x{1e-4, 2e-4, 3e-4};
  const std::vector<Sphere> s{{x, 1.5 * r0}};
  const BodyTemplate t = template_of(s);
  const double m = sphere_mass(1.5 * r0, density);
  EXPECT_EQ(t.centre_of_mass, x);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(t.moments[k], 0.4 * m * 2.25 * r0 * r0, 1e-15 * m * r0 * r0);
  EXPECT_EQ(t.orientation.w, 1.0);
  EXPECT_EQ(t.offsets[0], Vec3{});
}

// A generic body: three distinct moments, a consistent frame, and moments
// that do not depend on how the input is oriented.
TEST(BodyTemplate, AsymmetricBodyFrameAndRotationInvariance) {
  const auto s = asymmetric_body({1e-4, -1e-4, 2e-4});
  const BodyTemplate t = template_of(s);
  EXPECT_GT(t.moments.y - t.moments.x, 0.05 * t.moments.z);
  EXPECT_GT(t.moments.z - t.moments.y, 0.05 * t.moments.z);
  expect_consistent_frame(t, s);

  const Quat turn = normalised(Quat{0.3, {-0.5, 0.7, 0.2}});
  std::vector<Sphere> turned = s;
  for (auto& p : turned) p.x = rotate(turn, p.x);
  const BodyTemplate u = template_of(turned);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(u.moments[k], t.moments[k], 1e-13 * t.moments.z);
  expect_consistent_frame(u, turned);
}

TEST(BodyTemplate, RejectsBadInput) {
  const std::vector<Vec3> x{{0, 0, 0}, {1, 0, 0}};
  const std::vector<double> r{1.0, 1.0}, r1{1.0}, r0bad{1.0, 0.0};
  EXPECT_THROW(make_body_template({}, {}, 1.0), std::invalid_argument);
  EXPECT_THROW(make_body_template(x, r1, 1.0), std::invalid_argument);
  EXPECT_THROW(make_body_template(x, r0bad, 1.0), std::invalid_argument);
  EXPECT_THROW(make_body_template(x, r, 0.0), std::invalid_argument);
  const std::vector<Vec3> nan{{0, 0, 0}, {std::nan(""), 0, 0}};
  EXPECT_THROW(make_body_template(nan, r, 1.0), std::invalid_argument);
}
