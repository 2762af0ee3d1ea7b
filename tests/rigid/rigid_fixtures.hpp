#pragma once
// Shared shapes and helpers for the rigid-body tests. Units cgs; monomer
// radius 1e-5 cm (0.1 um), so the numbers have the DEM's magnitudes.
#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "core/quaternion.hpp"
#include "core/vec3.hpp"
#include "state/sphere_store.hpp"

namespace rigid_test {

using dustagg::Quat;
using dustagg::SphereStore;
using dustagg::Vec3;

inline constexpr double r0 = 1e-5;       // [cm]
inline constexpr double density = 2.0;   // [g/cm^3]

struct Sphere {
  Vec3 x;
  double r;
};

inline SphereStore store_of(const std::vector<Sphere>& spheres) {
  SphereStore s;
  for (const auto& p : spheres) s.add(p.x, p.r, density);
  return s;
}

inline Vec3 unit(const Vec3& a) { return a / dustagg::norm(a); }

// An irregular 3-D chain of five touching spheres of unequal radii (no other
// contacts): a generic asymmetric body, I1 : I2 : I3 = 0.43 : 0.69 : 1.
inline std::vector<Sphere> asymmetric_body(const Vec3& origin = {}) {
  const double r[5] = {1.0 * r0, 0.8 * r0, 1.2 * r0, 0.9 * r0, 1.1 * r0};
  const Vec3 dir[4] = {unit({1, 0.2, 0}), unit({0.3, 1, 0.2}), unit({-1, 0.4, 0.3}), unit({-1, -0.3, 0.2})};
  std::vector<Sphere> s{{origin, r[0]}};
  for (int k = 0; k < 4; ++k) s.push_back({s.back().x + (r[k] + r[k + 1]) * dir[k], r[k + 1]});
  return s;
}

// Equilateral triangle of equal touching spheres (side 2 r0) in a plane
// z = const, centred at `centre`.
inline std::vector<Sphere> triangle(const Vec3& centre = {}) {
  const double d = 2.0 * r0 / std::sqrt(3.0);  // centroid-vertex distance
  std::vector<Sphere> s;
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * dustagg::constants::pi * k / 3.0 + 0.3;
    s.push_back({centre + Vec3{d * std::cos(a), d * std::sin(a), 0.0}, r0});
  }
  return s;
}

struct NoForces {
  void operator()(SphereStore& s) const {
    for (auto& f : s.force) f = {};
    for (auto& t : s.torque) t = {};
  }
};

// Angle of the quaternion q relative to p (the rotation p^-1 q) [rad], in [0, pi].
inline double rotation_angle_between(const Quat& p, const Quat& q) {
  const Quat d = dustagg::conjugate(p) * q;
  return 2.0 * std::atan2(dustagg::norm(d.v), std::abs(d.w));
}

}  // namespace rigid_test
