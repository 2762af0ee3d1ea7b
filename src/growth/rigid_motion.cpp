#include "growth/rigid_motion.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace dustagg {

RigidMotion rigid_motion(const SphereStore& s) {
  RigidMotion r;
  const double mt = s.total_mass();
  r.centre_of_mass = s.centre_of_mass();
  r.velocity = s.momentum() / mt;
  Mat3 inertia;
  Vec3 l{};
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3 x = s.pos[i] - r.centre_of_mass;
    const Vec3 v = s.vel[i] - r.velocity;
    inertia += point_inertia(s.mass[i], x);
    for (int k = 0; k < 3; ++k) inertia(k, k) += s.inertia[i];
    l += s.mass[i] * cross(x, v) + s.inertia[i] * s.omega[i];
    r.kinetic_total += 0.5 * s.mass[i] * norm2(s.vel[i]) + 0.5 * s.inertia[i] * norm2(s.omega[i]);
  }
  r.angular_velocity = inverse(inertia) * l;  // sphere self-inertia keeps I invertible
  r.kinetic_rigid = 0.5 * mt * norm2(r.velocity) + 0.5 * dot(r.angular_velocity, l);

  // rigid fit of the centres' velocities: I_c W_c = L_c (point masses)
  Mat3 ic;
  Vec3 lc{};
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3 x = s.pos[i] - r.centre_of_mass;
    ic += point_inertia(s.mass[i], x);
    lc += s.mass[i] * cross(x, s.vel[i] - r.velocity);
  }
  // Collinear centres leave I_c singular along their line, where W_c does not
  // matter: a tiny isotropic term picks the smallest solution.
  const double tr = ic(0, 0) + ic(1, 1) + ic(2, 2);
  for (int k = 0; k < 3; ++k) ic(k, k) += 1e-12 * tr + 1e-300;
  r.angular_velocity_centres = inverse(ic) * lc;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3 x = s.pos[i] - r.centre_of_mass;
    const Vec3 u = s.vel[i] - r.velocity - cross(r.angular_velocity_centres, x);
    r.kinetic_internal_centres += 0.5 * s.mass[i] * norm2(u);
  }
  return r;
}

double non_rigid_displacement(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  const std::size_t n = a.size();
  Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    ca += Eigen::Vector3d(a[i].x, a[i].y, a[i].z);
    cb += Eigen::Vector3d(b[i].x, b[i].y, b[i].z);
  }
  ca /= static_cast<double>(n);
  cb /= static_cast<double>(n);
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i)
    h += (Eigen::Vector3d(a[i].x, a[i].y, a[i].z) - ca) * (Eigen::Vector3d(b[i].x, b[i].y, b[i].z) - cb).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Eigen::Matrix3d rot = svd.matrixV() * d * svd.matrixU().transpose();  // maps a onto b
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d pa = rot * (Eigen::Vector3d(a[i].x, a[i].y, a[i].z) - ca) + cb;
    worst = std::max(worst, (pa - Eigen::Vector3d(b[i].x, b[i].y, b[i].z)).norm());
  }
  return worst;
}

}  // namespace dustagg
