// Force and torque reduction, and the response of a body to applied forces
// and torques (translation and rotation from rest).
#include <gtest/gtest.h>

#include <cmath>

#include "rigid/body_store.hpp"
#include "rigid/rigid_integrator.hpp"
#include "rigid_fixtures.hpp"

using namespace dustagg;
using namespace dustagg::rigid;
using namespace rigid_test;

// Dimer at X -+ r x. Forces (0, -f, 0) on the left sphere and (0, f, 0) on
// the right one, and a spin torque (0, 0, t0) on the left sphere:
//   F = 0;  tau = (-r,0,0) x (0,-f,0) + (r,0,0) x (0,f,0) + t0 z = (2 r f + t0) z.
// Then a single force (f, 2f, 3f) on the right sphere of an unequal dimer:
//   F = (f, 2f, 3f), tau = (x_right - X) x F with x_right - X = 3r - 8r/3 = r/3
//   along y (m2 = 8 m1, see the template test): tau = (r/3)(3f, 0, -f).
TEST(Reduce, ForceAndTorqueAboutTheCentreOfMass) {
  const Vec3 c{1e-4, 2e-4, 3e-4};
  SphereStore s = store_of({{c - Vec3{r0, 0, 0}, r0}, {c + Vec3{r0, 0, 0}, r0}});
  s.add({0, 0, 1e-3}, r0, density);  // free, with a force that must not count
  BodyStore b;
  b.add_range(s, 0, 2);
  const double f = 1e-6, t0 = 3e-12;
  s.force = {{0, -f, 0}, {0, f, 0}, {1, 1, 1}};
  s.torque = {{0, 0, t0}, {}, {1, 1, 1}};
  reduce_forces(b, s);
  EXPECT_LT(norm(b.force[0]), 1e-30);
  EXPECT_LT(norm(b.torque[0] - Vec3{0, 0, 2 * r0 * f + t0}), 1e-14 * (2 * r0 * f + t0));

  SphereStore u = store_of({{c, r0}, {c + Vec3{0, 3 * r0, 0}, 2 * r0}});
  BodyStore bu;
  bu.add_range(u, 0, 2);
  const Vec3 x_com = c + Vec3{0, 3 * r0 * 8.0 / 9.0, 0};
  u.force = {{}, {f, 2 * f, 3 * f}};
  u.torque = {{}, {}};
  reduce_forces(bu, u);
  EXPECT_EQ(bu.force[0], (Vec3{f, 2 * f, 3 * f}));
  const Vec3 want{r0 / 3.0 * 3 * f, 0, -r0 / 3.0 * f};
  EXPECT_LT(norm(bu.torque[0] - want), 1e-12 * norm(want));
  EXPECT_LT(norm(cross(u.pos[1] - x_com, bu.force[0]) - want), 1e-12 * norm(want));
}

// A constant force through the centre of mass (F_i = F m_i / M on every
// member, so sum r_ij x F_i = (sum m_i r_ij) x F / M = 0): velocity Verlet is
// exact for constant acceleration, x = x0 + v0 t + F t^2 / (2M), v = v0 + F t / M,
// and the body does not start to turn.
TEST(ForcedMotion, ConstantForceGivesUniformAcceleration) {
  SphereStore s = store_of(asymmetric_body({1e-4, 0, -1e-4}));
  BodyStore b;
  b.add_range(s, 0, 5);
  const Vec3 v0{30, -10, 5}, force{2e-9, -1e-9, 4e-9};
  b.set_velocity(0, v0, {});
  const Vec3 x0 = b.pos[0];
  const Quat q0 = b.q[0];
  auto push = [&](SphereStore& st) {
    for (std::size_t i = 0; i < st.size(); ++i) {
      st.force[i] = force * (st.mass[i] / b.mass[0]);
      st.torque[i] = {};
    }
  };
  push(s);
  reduce_forces(b, s);
  const double dt = 1e-10;
  const int n = 10000;
  for (int k = 0; k < n; ++k) step(b, s, dt, push);
  const double t = n * dt;
  const Vec3 a = force / b.mass[0];
  const Vec3 x_want = x0 + v0 * t + 0.5 * t * t * a, v_want = v0 + a * t;
  EXPECT_LT(norm(b.pos[0] - x_want), 1e-12 * norm(x_want - x0));
  EXPECT_LT(norm(b.vel[0] - v_want), 1e-12 * norm(v_want));
  // Turning rate from the roundoff torque only: far below |a| t / r.
  EXPECT_LT(norm(b.omega_b[0]), 1e-10 * norm(a) * t / r0);
  EXPECT_LT(rotation_angle_between(q0, b.q[0]), 1e-12);
  // Members moved with it: their velocities are v.
  for (std::size_t i = 0; i < 5; ++i) EXPECT_LT(norm(s.vel[i] - v_want), 1e-9 * norm(v_want));
}

// A torque tau along principal axis k, from rest (spin torques tau/5 on each
// member, so no force): w_b stays along e_k (w x I w = 0), so
//   w_b = (tau / I_k) t e_k,  turned angle theta = tau t^2 / (2 I_k),
// exactly for velocity Verlet (the drift uses w at half steps: sum of
// dt * tau/I_k (n + 1/2) dt over n < N is tau/I_k (N dt)^2 / 2), and
// q = q0 (x) exp(theta/2 e_k).
TEST(ForcedMotion, TorqueAboutAPrincipalAxisFromRest) {
  for (int k = 0; k < 3; ++k) {
    SphereStore s = store_of(asymmetric_body({-1e-4, 2e-4, 0}));
    BodyStore b;
    b.add_range(s, 0, 5);
    const Quat q0 = b.q[0];
    Vec3 ek{};
    ek[k] = 1.0;
    const Vec3 axis = rotate(q0, ek);  // inertial direction of principal axis k
    const double tau = 1e-11;          // [dyn cm]
    auto twist = [&](SphereStore& st) {
      for (std::size_t i = 0; i < st.size(); ++i) {
        st.force[i] = {};
        st.torque[i] = axis * (tau / 5.0);
      }
    };
    twist(s);
    reduce_forces(b, s);
    const double dt = 1e-10;
    const int n = 20000;
    for (int it = 0; it < n; ++it) step(b, s, dt, twist);
    const double t = n * dt, ik = b.moments[0][k];
    const double w_want = tau / ik * t, theta = 0.5 * tau / ik * t * t;
    EXPECT_LT(norm(b.omega_b[0] - w_want * ek), 1e-11 * w_want) << "axis " << k;
    const Quat q_want = q0 * exp_pure(0.5 * theta * ek);
    EXPECT_LT(rotation_angle_between(q_want, b.q[0]), 1e-11 * theta) << "axis " << k << " theta " << theta;
    EXPECT_GT(theta, 1.0) << "the test turns the body by more than a radian";
    EXPECT_LT(norm(b.vel[0]), 1e-30);
  }
}

// A torque in a general direction, from rest: the first step gives
// w = I^-1 tau dt (I the inertial-frame tensor of the template) up to the
// gyroscopic term, which is O((dt |w|)) relative: tau = I alpha.
TEST(ForcedMotion, GeneralTorqueFromRestFollowsTheInertiaTensor) {
  SphereStore s = store_of(asymmetric_body({3e-4, 0, 0}));
  std::vector<Vec3> x(s.pos.begin(), s.pos.end());
  const BodyTemplate tpl = make_body_template_from_masses(x, s.radius, s.mass);
  BodyStore b;
  b.add_range(s, 0, 5);
  const Vec3 tau{1e-13, -2e-13, 0.5e-13};
  auto twist = [&](SphereStore& st) {
    for (std::size_t i = 0; i < st.size(); ++i) {
      st.force[i] = {};
      st.torque[i] = i == 2 ? tau : Vec3{};
    }
  };
  twist(s);
  reduce_forces(b, s);
  const double dt = 1e-10;
  step(b, s, dt, twist);
  const Vec3 alpha = b.omega_inertial(0) / dt;
  const Vec3 i_alpha = tpl.inertia_tensor * alpha;
  EXPECT_LT(norm(i_alpha - tau), 1e-9 * norm(tau));
  const Vec3 alpha_want = inverse(tpl.inertia_tensor) * tau;
  EXPECT_GT(norm(cross(alpha_want, tau)), 0.1 * norm(alpha_want) * norm(tau)) << "alpha is not parallel to tau here";
}
