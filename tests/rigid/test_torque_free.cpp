// Torque-free rotation: the symmetric top's precession, conservation of
// energy and inertial angular momentum for an asymmetric body, the
// intermediate-axis flip, and time reversibility. Every run goes through the
// full engine order (step(): kicks, drift, member update, reduce).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/constants.hpp"
#include "rigid/body_store.hpp"
#include "rigid/rigid_integrator.hpp"
#include "rigid_fixtures.hpp"

using namespace dustagg;
using namespace dustagg::rigid;
using namespace rigid_test;

namespace {

struct Drift {
  double energy = 0.0;            // max |E - E0| / E0
  double angular_momentum = 0.0;  // max |L - L0| / |L0|
  int newton_iterations = 0;      // most used in one implicit half-kick
};

// n torque-free steps of one body with body-frame angular velocity w_b.
Drift run_torque_free(const std::vector<Sphere>& shape, const Vec3& w_b, double dt, int n) {
  SphereStore s = store_of(shape);
  BodyStore b;
  b.add_range(s, 0, shape.size());
  b.vel[0] = {3.0, -1.0, 2.0};
  b.omega_b[0] = w_b;
  NoForces none;
  none(s);
  reduce_forces(b, s);
  const double e0 = kinetic_energy(b);
  const Vec3 l0 = angular_momentum(b, {});
  Drift d;
  for (int k = 0; k < n; ++k) {
    d.newton_iterations = std::max(d.newton_iterations, step(b, s, dt, none));
    if (k % 64 == 63 || k == n - 1) {
      d.energy = std::max(d.energy, std::abs(kinetic_energy(b) - e0) / e0);
      d.angular_momentum = std::max(d.angular_momentum, norm(angular_momentum(b, {}) - l0) / norm(l0));
    }
  }
  return d;
}

double wrap(double a) { return std::remainder(a, 2.0 * constants::pi); }

}  // namespace

// Symmetric top: the triangle (I1 = I2 = 3.2, I3 = 5.2 m r^2). Euler's
// equations with I1 = I2: w3 = const and
//   dw1/dt = -Omega w2,  dw2/dt = Omega w1,  Omega = (I3 - I1)/I1 w3,
// so (w1, w2) turns about the symmetry axis at Omega. Each half-kick is the
// implicit midpoint rule for this linear rotation over dt/2, i.e. a Cayley
// transform turning by 2 atan(Omega dt/4); per step 4 atan(Omega dt/4), so the
// phase lags Omega t by N (Omega dt)^3 / 48 after N steps (checked to
// roundoff, which also checks Omega itself). In the inertial frame L is
// constant and the symmetry axis e3 precesses about L at |L| / I1.
TEST(TorqueFree, SymmetricTopPrecessesAtTheAnalyticRate) {
  SphereStore s = store_of(triangle());
  BodyStore b;
  b.add_range(s, 0, 3);
  const Vec3 I = b.moments[0];
  ASSERT_EQ(I.x, I.y);
  const double w3 = 1e5, a = 0.5e5;  // [rad/s]
  b.omega_b[0] = {a, 0.0, w3};
  const double omega = (I.z - I.x) / I.x * w3;  // 0.625 w3
  EXPECT_NEAR(omega, 0.625 * w3, 1e-12 * w3);
  const double dt = 1e-8;  // dt |w| = 1.1e-3, Omega dt = 6.25e-4: 1.0e4 steps per period
  const int n = 200000;    // 19.9 periods
  NoForces none;
  none(s);
  reduce_forces(b, s);
  const Vec3 l0 = angular_momentum(b, b.pos[0]);
  const Vec3 lhat = l0 / norm(l0);
  auto e3_in_plane = [&] {
    const Vec3 e3 = rotate(b.q[0], {0, 0, 1});
    return e3 - dot(e3, lhat) * lhat;
  };
  const Vec3 p0 = e3_in_plane();
  double precession = 0.0;  // unwrapped angle of e3 about L
  Vec3 p_last = p0;
  double l_err = 0.0;
  for (int k = 1; k <= n; ++k) {
    step(b, s, dt, none);
    if (k % 100 == 0) {
      const Vec3 p = e3_in_plane();
      precession += std::atan2(dot(cross(p_last, p), lhat), dot(p_last, p));
      p_last = p;
      l_err = std::max(l_err, norm(angular_momentum(b, b.pos[0]) - l0) / norm(l0));
    }
  }
  const double t = n * dt;
  const Vec3 w = b.omega_b[0];
  EXPECT_EQ(w.z, w3) << "w3 is exactly constant for I1 = I2";
  EXPECT_NEAR(std::hypot(w.x, w.y), a, 1e-12 * a);
  const double phase = std::atan2(w.y, w.x);
  const double discrete = n * 4.0 * std::atan(0.25 * omega * dt);
  const double err_analytic = wrap(phase - omega * t), err_discrete = wrap(phase - discrete);
  const double predicted_lag = -n * std::pow(omega * dt, 3) / 48.0;
  std::printf("symmetric top: Omega t = %.3f rad, phase error vs analytic %.3e rad (predicted %.3e), "
              "vs Cayley %.2e rad; |L| drift %.2e; precession about L %.6f vs |L| t / I1 = %.6f rad\n",
              omega * t, err_analytic, predicted_lag, err_discrete, l_err, precession, norm(l0) / I.x * t);
  EXPECT_GT(omega * t, 39.0 * constants::pi);  // > 19 periods
  EXPECT_LT(std::abs(err_discrete), 1e-9);
  EXPECT_LT(std::abs(err_analytic), 1.1 * std::abs(predicted_lag));
  // The orientation update's bounded O((dt|w|)^2) wobble of L's direction
  // (coefficient measured in StepSizeLimitForConservation); dt|w| = 1.1e-3 here.
  const double dtw = dt * norm(Vec3{a, 0.0, w3});
  EXPECT_LT(l_err, 0.05 * dtw * dtw);
  const double prec_want = norm(l0) / I.x * t;
  EXPECT_LT(std::abs(precession - prec_want), 1e-7 * prec_want);
}

// Asymmetric body at the DEM's magnitudes: dt = 1e-11 s, |w| = 1e5 rad/s
// (dt |w| = 1e-6), 1e5 steps. The implicit-midpoint kicks conserve E exactly
// (to the Newton tolerance); the paper's orientation update moves the
// direction of L at O((dt |w|)^2). Both must stay within 1e-8 relative.
TEST(TorqueFree, AsymmetricBodyConservesEnergyAndAngularMomentum) {
  const Vec3 w = unit({0.6, -0.5, 0.62}) * 1e5;
  const Drift d = run_torque_free(asymmetric_body({1e-4, 2e-4, -1e-4}), w, 1e-11, 100000);
  std::printf("asymmetric, dt|w| = 1e-6, 1e5 steps: |dE|/E = %.2e, |dL|/|L| = %.2e, Newton iterations <= %d\n",
              d.energy, d.angular_momentum, d.newton_iterations);
  EXPECT_LT(d.energy, 1e-8);
  EXPECT_LT(d.angular_momentum, 1e-8);
  EXPECT_LE(d.newton_iterations, 3);
}

// How large dt |w| may be for 1e-8 over 1e5 steps. The run covers 1e5 dt |w|
// radians, so the larger steps span many flips of the intermediate axis.
// Energy stays at roundoff at every step size (implicit-midpoint kicks); the
// L error is the orientation update's bounded wobble, <= 0.05 (dt|w|)^2 once
// above roundoff (measured: 3.0e-2 (dt|w|)^2), so 1e-8 holds up to
// dt|w| ~ 5e-4.
TEST(TorqueFree, StepSizeLimitForConservation) {
  const Vec3 w = unit({0.6, -0.5, 0.62}) * 1e5;
  const auto shape = asymmetric_body();
  double last_pass = 0.0;
  bool all_passed = true;
  for (double dtw : {1e-6, 1e-5, 1e-4, 3e-4, 5e-4, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1}) {
    const Drift d = run_torque_free(shape, w, dtw / norm(w), 100000);
    std::printf("dt|w| = %.0e: |dE|/E = %.2e, |dL|/|L| = %.2e (%.3f (dt|w|)^2), Newton <= %d\n", dtw, d.energy,
                d.angular_momentum, d.angular_momentum / (dtw * dtw), d.newton_iterations);
    EXPECT_LT(d.energy, 1e-13) << "dt|w| = " << dtw;
    EXPECT_LT(d.newton_iterations, implicit_kick_max_iterations) << "dt|w| = " << dtw;
    if (dtw >= 1e-4) {
      EXPECT_LT(d.angular_momentum, 0.05 * dtw * dtw) << "dt|w| = " << dtw;
    }
    all_passed = all_passed && d.angular_momentum < 1e-8;
    if (all_passed) last_pass = dtw;
  }
  std::printf("1e-8 over 1e5 steps holds up to dt|w| = %.0e\n", last_pass);
  EXPECT_GE(last_pass, 3e-4);
}

// Intermediate-axis (Dzhanibekov) flip: spun about axis 2 (I1 < I2 < I3) with
// small components along the others, w2 reverses again and again (the
// linearised growth rate is w sqrt((I2 - I1)(I3 - I2) / (I1 I3))); about axis
// 1 or 3 the same perturbation stays small and the main component keeps its
// sign. E and L stay conserved through the flips.
TEST(TorqueFree, IntermediateAxisFlips) {
  const auto shape = asymmetric_body();
  const double wmag = 1e5, eps = 1e-3, dt = 1e-8;  // dt |w| = 1e-3
  const int n = 200000;
  for (int axis = 0; axis < 3; ++axis) {
    SphereStore s = store_of(shape);
    BodyStore b;
    b.add_range(s, 0, 5);
    Vec3 w{eps * wmag, eps * wmag, eps * wmag};
    w[axis] = wmag;
    b.omega_b[0] = w;
    NoForces none;
    none(s);
    reduce_forces(b, s);
    const double e0 = kinetic_energy(b);
    const Vec3 l0 = angular_momentum(b, {});
    int sign_changes = 0;
    double lowest = w[axis];
    double prev = w[axis];
    for (int k = 0; k < n; ++k) {
      step(b, s, dt, none);
      const double c = b.omega_b[0][axis];
      if ((c < 0) != (prev < 0)) ++sign_changes;
      prev = c;
      lowest = std::min(lowest, c);
    }
    const double de = std::abs(kinetic_energy(b) - e0) / e0;
    const double dl = norm(angular_momentum(b, {}) - l0) / norm(l0);
    std::printf("spin about axis %d: %d sign changes, lowest w_%d / w0 = %.4f; |dE|/E = %.1e, |dL|/|L| = %.1e\n",
                axis + 1, sign_changes, axis + 1, lowest / wmag, de, dl);
    EXPECT_LT(de, 1e-13);
    EXPECT_LT(dl, 0.05 * 1e-6);  // 0.05 (dt|w|)^2
    if (axis == 1) {
      EXPECT_GE(sign_changes, 3);
      EXPECT_LT(lowest, -0.99 * wmag) << "a full reversal";
    } else {
      EXPECT_EQ(sign_changes, 0);
      EXPECT_GT(lowest, 0.99 * wmag);
    }
  }
}

// Time reversibility: n steps, reverse v and w, n steps: back to the start.
TEST(TorqueFree, StepIsTimeReversible) {
  SphereStore s = store_of(asymmetric_body({1e-4, 0, 0}));
  BodyStore b;
  b.add_range(s, 0, 5);
  b.set_velocity(0, {10, 20, -5}, unit({0.3, 1, -0.4}) * 1e6);
  const double dt = 1e-8;  // dt |w| = 1e-2
  NoForces none;
  none(s);
  reduce_forces(b, s);
  const Quat q0 = b.q[0];
  const Vec3 x0 = b.pos[0], w0 = b.omega_b[0];
  const int n = 20000;
  for (int k = 0; k < n; ++k) step(b, s, dt, none);
  EXPECT_GT(rotation_angle_between(q0, b.q[0]), 0.1) << "it did turn";
  b.vel[0] = -b.vel[0];
  b.omega_b[0] = -b.omega_b[0];
  for (int k = 0; k < n; ++k) step(b, s, dt, none);
  EXPECT_LT(rotation_angle_between(q0, b.q[0]), 1e-10);
  EXPECT_LT(norm(b.omega_b[0] + w0), 1e-10 * norm(w0));
  EXPECT_LT(norm(b.pos[0] - x0), 1e-12 * norm(x0));
}
