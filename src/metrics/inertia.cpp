#include "metrics/inertia.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace dustagg::metrics {

namespace {

void check_input(std::span<const Vec3> x, std::span<const double> r, double density) {
  if (x.empty()) throw std::invalid_argument("metrics: no spheres");
  if (x.size() != r.size())
    throw std::invalid_argument("metrics: " + std::to_string(x.size()) + " positions but " +
                                std::to_string(r.size()) + " radii");
  if (!(density > 0.0) || !std::isfinite(density))
    throw std::invalid_argument("metrics: density must be finite and > 0");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i].x) || !std::isfinite(x[i].y) || !std::isfinite(x[i].z))
      throw std::invalid_argument("metrics: sphere " + std::to_string(i) + " has a non-finite position");
    if (!(r[i] > 0.0) || !std::isfinite(r[i]))
      throw std::invalid_argument("metrics: sphere " + std::to_string(i) + " has radius " +
                                  number_text(r[i]) + " (must be finite and > 0)");
  }
}

}  // namespace

MassProperties mass_properties(std::span<const Vec3> x, std::span<const double> r, double density,
                               InertiaConvention convention) {
  check_input(x, r, density);
  const std::size_t n = x.size();
  MassProperties mp;

  // Weights w_i = r_i^3; M = 4/3 pi rho sum w_i. Working with w keeps the
  // dimensionless alpha_k free of the density and of pi.
  double w_sum = 0.0;
  Vec3 wx;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = r[i] * r[i] * r[i];
    w_sum += w;
    wx += w * x[i];
  }
  const Vec3 com = wx / w_sum;
  const double mass_per_w = 4.0 / 3.0 * constants::pi * density;  // m_i = mass_per_w * r_i^3

  // Second pass about the centre of mass (two passes avoid the cancellation
  // of sum m x^2 - M x_com^2 for aggregates far from the origin).
  double sxx = 0, syy = 0, szz = 0, sxy = 0, sxz = 0, syz = 0, self = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = r[i] * r[i] * r[i];
    const Vec3 d = x[i] - com;
    sxx += w * d.x * d.x;
    syy += w * d.y * d.y;
    szz += w * d.z * d.z;
    sxy += w * d.x * d.y;
    sxz += w * d.x * d.z;
    syz += w * d.y * d.z;
    self += 0.4 * w * r[i] * r[i];
  }
  if (convention == InertiaConvention::point_mass) self = 0.0;

  // Tensor in units of w (i.e. divided by mass_per_w).
  Eigen::Matrix3d t;
  t << syy + szz + self, -sxy, -sxz,  //
      -sxy, sxx + szz + self, -syz,   //
      -sxz, -syz, sxx + syy + self;

  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(t);
  if (solver.info() != Eigen::Success) throw std::runtime_error("metrics: inertia eigen-solver failed");
  // Eigen sorts ascending; we want I1 >= I2 >= I3.
  const Eigen::Vector3d ev = solver.eigenvalues();
  const Eigen::Matrix3d evec = solver.eigenvectors();

  mp.volume = 4.0 / 3.0 * constants::pi * w_sum;
  mp.mass = mass_per_w * w_sum;
  mp.a_eff = std::cbrt(w_sum);
  mp.centre_of_mass = com;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) mp.tensor[a][b] = mass_per_w * t(a, b);

  const double unit = 0.4 * w_sum * mp.a_eff * mp.a_eff;  // 0.4 M a_eff^2 in units of w
  for (int k = 0; k < 3; ++k) {
    const int col = 2 - k;
    // Round-off can leave a tiny negative eigenvalue for point-mass
    // collinear sets; the exact value is 0.
    const double lam = std::max(ev(col), 0.0);
    mp.moments[k] = mass_per_w * lam;
    mp.alpha[k] = lam / unit;
    Vec3 axis{evec(0, col), evec(1, col), evec(2, col)};
    double skew = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double s = dot(x[i] - com, axis);
      skew += r[i] * r[i] * r[i] * s * s * s;
    }
    if (skew < 0.0) axis = -axis;
    mp.axes[k] = axis;
  }
  return mp;
}

std::vector<Vec3> to_principal_frame(std::span<const Vec3> x, const MassProperties& mp) {
  std::vector<Vec3> out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec3 d = x[i] - mp.centre_of_mass;
    out[i] = {dot(d, mp.axes[0]), dot(d, mp.axes[1]), dot(d, mp.axes[2])};
  }
  return out;
}

}  // namespace dustagg::metrics
