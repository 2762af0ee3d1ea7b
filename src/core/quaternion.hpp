#pragma once
// Unit quaternions q = (w, v) for rotations (SPEC section 4):
//   rotate(q, p) = p + 2 w (v x p) + 2 v x (v x p)   (body frame -> inertial frame)
//   inverse rotation: the same with -v.
#include <cmath>

#include "core/mat3.hpp"
#include "core/vec3.hpp"

namespace dustagg {

struct Quat {
  double w = 1.0;
  Vec3 v{};
};

constexpr Quat operator*(const Quat& a, const Quat& b) {
  return {a.w * b.w - dot(a.v, b.v), a.w * b.v + b.w * a.v + cross(a.v, b.v)};
}

inline Quat normalised(const Quat& q) {
  const double n = std::sqrt(q.w * q.w + norm2(q.v));
  return {q.w / n, q.v / n};
}

constexpr Quat conjugate(const Quat& q) { return {q.w, -q.v}; }

constexpr Vec3 rotate(const Quat& q, const Vec3& p) {
  const Vec3 t = cross(q.v, p);
  return p + 2.0 * q.w * t + 2.0 * cross(q.v, t);
}

constexpr Vec3 rotate_inverse(const Quat& q, const Vec3& p) { return rotate(conjugate(q), p); }

// exp of the pure quaternion (0, a): (cos|a|, sin|a| a/|a|).
inline Quat exp_pure(const Vec3& a) {
  const double t = norm(a);
  if (t < 1e-300) return {1.0, a};
  return {std::cos(t), a * (std::sin(t) / t)};
}

// The rotation matrix of q (columns: the body axes in the inertial frame).
constexpr Mat3 to_matrix(const Quat& q) {
  Mat3 m;
  const Vec3 ex = rotate(q, {1, 0, 0}), ey = rotate(q, {0, 1, 0}), ez = rotate(q, {0, 0, 1});
  for (int r = 0; r < 3; ++r) {
    m(r, 0) = ex[r];
    m(r, 1) = ey[r];
    m(r, 2) = ez[r];
  }
  return m;
}

}  // namespace dustagg
