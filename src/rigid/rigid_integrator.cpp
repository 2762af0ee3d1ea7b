#include "rigid/rigid_integrator.hpp"

#include <cmath>
#include <limits>

#include "core/mat3.hpp"

namespace dustagg::rigid {

namespace {
Vec3 times(const Vec3& a, const Vec3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
constexpr double eps = std::numeric_limits<double>::epsilon();
}  // namespace

Vec3 angular_acceleration(const Vec3& moments, const Vec3& omega_b, const Vec3& torque_b) {
  const Vec3 gyro = cross(omega_b, times(moments, omega_b));  // w x I w
  const Vec3 t = torque_b - gyro;
  return {t.x / moments.x, t.y / moments.y, t.z / moments.z};
}

int solve_implicit_kick(const Vec3& moments, const Vec3& torque_b, double h, Vec3* omega_b) {
  const Vec3 w_half = *omega_b;  // w0
  // (w x I w)_1 = (I3 - I2) w2 w3 and cyclic, so
  //   G(w) = w - w_half - h I^-1 (tau - w x I w),
  //   dG/dw = 1 + h [[0, c1 w3, c1 w2], [c2 w3, 0, c2 w1], [c3 w2, c3 w1, 0]],
  // c1 = (I3 - I2)/I1, c2 = (I1 - I3)/I2, c3 = (I2 - I1)/I3.
  const double c1 = (moments.z - moments.y) / moments.x;
  const double c2 = (moments.x - moments.z) / moments.y;
  const double c3 = (moments.y - moments.x) / moments.z;
  Vec3 w = w_half + h * angular_acceleration(moments, w_half, torque_b);  // explicit predictor
  double last = std::numeric_limits<double>::infinity();
  for (int it = 1; it <= implicit_kick_max_iterations; ++it) {
    const Vec3 g = w - w_half - h * angular_acceleration(moments, w, torque_b);
    Mat3 j = Mat3::identity();
    j(0, 1) = h * c1 * w.z;
    j(0, 2) = h * c1 * w.y;
    j(1, 0) = h * c2 * w.z;
    j(1, 2) = h * c2 * w.x;
    j(2, 0) = h * c3 * w.y;
    j(2, 1) = h * c3 * w.x;
    const Vec3 delta = -(inverse(j) * g);
    w += delta;
    const double d = norm(delta), scale = norm(w);
    // Converged to roundoff, or stalled at roundoff level (no longer halving).
    if (d <= 4.0 * eps * scale || (d <= 1e-12 * scale && d > 0.5 * last)) {
      *omega_b = w;
      return it;
    }
    last = d;
  }
  *omega_b = w;
  return implicit_kick_max_iterations;
}

void reduce_forces(BodyStore& b, const SphereStore& s) {
  for (std::size_t j = 0; j < b.size(); ++j) {
    Vec3 f{}, t{};
    const Vec3 xj = b.pos[j];
    for (std::uint32_t k = b.member_begin[j]; k < b.member_begin[j + 1]; ++k) {
      const std::uint32_t i = b.member[k];
      f += s.force[i];
      t += cross(s.pos[i] - xj, s.force[i]) + s.torque[i];
    }
    b.force[j] = f;
    b.torque[j] = t;
  }
}

int half_kick(BodyStore& b, double dt) {
  const double h = 0.5 * dt;
  int worst = 0;
  for (std::size_t j = 0; j < b.size(); ++j) {
    b.vel[j] += b.force[j] * (h / b.mass[j]);
    // Implicit midpoint: w' = w + h alpha(u), u = (w + w')/2  <=>  u = w + h/2 alpha(u), w' = 2u - w.
    const Vec3 tau_b = rotate_inverse(b.q[j], b.torque[j]);
    const Vec3 w = b.omega_b[j];
    Vec3 u = w;
    const int it = solve_implicit_kick(b.moments[j], tau_b, 0.5 * h, &u);
    b.omega_b[j] = 2.0 * u - w;
    if (it > worst) worst = it;
  }
  return worst;
}

void drift(BodyStore& b, double dt) {
  for (std::size_t j = 0; j < b.size(); ++j) {
    b.pos[j] += b.vel[j] * dt;
    b.q[j] = normalised(b.q[j] * exp_pure(b.omega_b[j] * (0.5 * dt)));
  }
}

double translational_kinetic_energy(const BodyStore& b) {
  double e = 0.0;
  for (std::size_t j = 0; j < b.size(); ++j) e += 0.5 * b.mass[j] * norm2(b.vel[j]);
  return e;
}

double rotational_kinetic_energy(const BodyStore& b) {
  double e = 0.0;
  for (std::size_t j = 0; j < b.size(); ++j) e += 0.5 * dot(b.omega_b[j], times(b.moments[j], b.omega_b[j]));
  return e;
}

Vec3 momentum(const BodyStore& b) {
  Vec3 p{};
  for (std::size_t j = 0; j < b.size(); ++j) p += b.mass[j] * b.vel[j];
  return p;
}

Vec3 angular_momentum(const BodyStore& b, const Vec3& about) {
  Vec3 l{};
  for (std::size_t j = 0; j < b.size(); ++j)
    l += b.mass[j] * cross(b.pos[j] - about, b.vel[j]) + rotate(b.q[j], times(b.moments[j], b.omega_b[j]));
  return l;
}

}  // namespace dustagg::rigid
