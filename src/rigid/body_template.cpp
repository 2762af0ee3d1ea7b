#include "rigid/body_template.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "core/error.hpp"
#include "state/sphere_store.hpp"

namespace dustagg::rigid {

namespace {

constexpr double degenerate_tolerance = 1e-12;  // relative to I3

void check_input(std::span<const Vec3> x, std::span<const double> r, std::span<const double> m) {
  if (x.empty()) throw std::invalid_argument("rigid body: no spheres");
  if (x.size() != r.size() || x.size() != m.size())
    throw std::invalid_argument("rigid body: " + std::to_string(x.size()) + " positions, " +
                                std::to_string(r.size()) + " radii, " + std::to_string(m.size()) + " masses");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i].x) || !std::isfinite(x[i].y) || !std::isfinite(x[i].z))
      throw std::invalid_argument("rigid body: sphere " + std::to_string(i) + " has a non-finite position");
    if (!(r[i] > 0.0) || !std::isfinite(r[i]))
      throw std::invalid_argument("rigid body: sphere " + std::to_string(i) + " has radius " +
                                  number_text(r[i]) + " (must be finite and > 0)");
    if (!(m[i] > 0.0) || !std::isfinite(m[i]))
      throw std::invalid_argument("rigid body: sphere " + std::to_string(i) + " has mass " +
                                  number_text(m[i]) + " (must be finite and > 0)");
  }
}

Vec3 unit(const Vec3& a) { return a / norm(a); }

// Sign rule for a non-degenerate axis: largest-magnitude component positive.
Vec3 fix_sign(const Vec3& a) {
  int k = 0;
  for (int c = 1; c < 3; ++c)
    if (std::abs(a[c]) > std::abs(a[k])) k = c;
  return a[k] < 0.0 ? -a : a;
}

// The inertial basis vector most nearly perpendicular to u, projected onto the
// plane perpendicular to u and normalised.
Vec3 in_plane_axis(const Vec3& u) {
  int k = 0;
  for (int c = 1; c < 3; ++c)
    if (std::abs(u[c]) < std::abs(u[k])) k = c;
  Vec3 e{};
  e[k] = 1.0;
  return unit(e - dot(u, e) * u);
}

}  // namespace

BodyTemplate make_body_template_from_masses(std::span<const Vec3> x, std::span<const double> r,
                                            std::span<const double> m) {
  check_input(x, r, m);
  const std::size_t n = x.size();
  BodyTemplate t;

  Vec3 mx{};
  for (std::size_t i = 0; i < n; ++i) {
    t.mass += m[i];
    mx += m[i] * x[i];
  }
  t.centre_of_mass = mx / t.mass;

  // Second pass about the centre of mass (avoids the cancellation of
  // sum m x^2 - M X^2 for bodies far from the origin).
  for (std::size_t i = 0; i < n; ++i) {
    t.inertia_tensor += point_inertia(m[i], x[i] - t.centre_of_mass);
    const double self = 0.4 * m[i] * r[i] * r[i];
    for (int k = 0; k < 3; ++k) t.inertia_tensor(k, k) += self;
  }

  Eigen::Matrix3d ie;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) ie(a, b) = 0.5 * (t.inertia_tensor(a, b) + t.inertia_tensor(b, a));
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(ie);
  if (solver.info() != Eigen::Success) throw std::runtime_error("rigid body: inertia eigen-solver failed");
  const Eigen::Vector3d ev = solver.eigenvalues();  // ascending
  const Eigen::Matrix3d evec = solver.eigenvectors();
  auto column = [&](int k) { return Vec3{evec(0, k), evec(1, k), evec(2, k)}; };

  double lam[3] = {ev(0), ev(1), ev(2)};
  const double tol = degenerate_tolerance * lam[2];
  const bool d01 = lam[1] - lam[0] <= tol;
  const bool d12 = lam[2] - lam[1] <= tol;
  Vec3 a0, a1, a2;
  if (d01 && d12) {
    const double mean = (lam[0] + lam[1] + lam[2]) / 3.0;
    lam[0] = lam[1] = lam[2] = mean;
    a0 = {1, 0, 0};
    a1 = {0, 1, 0};
    a2 = {0, 0, 1};
  } else if (d01) {
    lam[0] = lam[1] = 0.5 * (lam[0] + lam[1]);
    a2 = fix_sign(unit(column(2)));
    a0 = in_plane_axis(a2);
    a1 = cross(a2, a0);
  } else if (d12) {
    lam[1] = lam[2] = 0.5 * (lam[1] + lam[2]);
    a0 = fix_sign(unit(column(0)));
    a1 = in_plane_axis(a0);
    a2 = cross(a0, a1);
  } else {
    a0 = fix_sign(unit(column(0)));
    a1 = fix_sign(unit(column(1)));
    a2 = cross(a0, a1);
  }
  t.moments = {lam[0], lam[1], lam[2]};
  t.axes = {a0, a1, a2};

  Eigen::Matrix3d rot;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) rot(k, c) = t.axes[c][k];
  Eigen::Quaterniond qe(rot);
  qe.normalize();
  Quat q{qe.w(), {qe.x(), qe.y(), qe.z()}};
  if (q.w < 0.0) q = {-q.w, -q.v};
  t.orientation = q;

  // Offsets through q itself, so that rotate(q, offset) reproduces d_i to
  // roundoff whatever the error of q against R.
  t.offsets.resize(n);
  for (std::size_t i = 0; i < n; ++i) t.offsets[i] = rotate_inverse(q, x[i] - t.centre_of_mass);
  return t;
}

BodyTemplate make_body_template(std::span<const Vec3> x, std::span<const double> r, double density) {
  if (!(density > 0.0) || !std::isfinite(density))
    throw std::invalid_argument("rigid body: density must be finite and > 0");
  std::vector<double> m(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) m[i] = sphere_mass(r[i], density);
  return make_body_template_from_masses(x, r, m);
}

}  // namespace dustagg::rigid
