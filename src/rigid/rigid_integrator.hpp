#pragma once
// Velocity Verlet (kick-drift-kick) for rigid bodies, split so that the engine
// calls it around its force computation (SPEC section 4).
//
// Translation (inertial frame):  v += F/M dt/2;  x += v dt;  v += F/M dt/2.
// Rotation (body frame, Euler's equations):
//   alpha_b(w) = I_b^-1 (tau_b - w x I_b w),   tau_b = rotate_inverse(q, tau)
//   half-kick: w <- w + dt/2 alpha_b(w_mid),  w_mid = (w + w_new) / 2   (implicit midpoint)
//   drift:     q^{n+1} = q^n (x) exp(dt/2 (0, w^{n+1/2})), renormalised;  x += v dt
// The first half-kick uses q^n and the torque at t^n, the second q^{n+1} and
// the torque at t^{n+1}; tau_b is held fixed within a half-kick, so only the
// gyroscopic term w x I w is implicit. It is solved by Newton's method on the
// 3x3 system u = w + dt/4 alpha_b(u), w_new = 2u - w (quadratic convergence
// to a correction <= 4 eps |u|; two iterations up to dt|w| = 3e-3, three up
// to 0.1, measured).
//
// Why this scheme (rather than an explicit first and a fixed-point implicit
// second half-kick, which is also second order and reversible): it is the
// Strang splitting kick(dt/2) drift(dt) kick(dt/2) with each sub-step a
// symmetric map, hence second order and time-reversible
// ((q, w) -> (q', w') and (q', -w') -> (q, -w)); and the implicit midpoint
// rule conserves every quadratic invariant of the kick's ODE: for a
// torque-free body 2E = w.I w and |L|^2 = |I w|^2 exactly (roundoff) at every
// integer and half step, and with a torque the energy changes by exactly
// dt/2 tau_b.w_mid per half-kick. The explicit/implicit pair conserves them only
// at half steps, with an O((dt|w|)^2) wobble at the integer steps where the
// engine measures (both were tried; this one also has a ~1.5x smaller L error).
// What is left is the paper's orientation update: the DIRECTION of the
// inertial angular momentum L = R I_b w_b wobbles at O((dt|w|)^2), bounded
// (no secular drift seen over 2e4 radians): for the test bodies |dL|/|L| <=
// 3e-2 (dt|w|)^2 within 1e5 steps (tests/rigid/test_torque_free.cpp) and
// <= 7e-2 (dt|w|)^2 over 2e6 steps.
//
// Validity: dt|w| << 1; 1e-8 relative conservation of L needs dt|w| <~ 5e-4
// over 1e5 steps, <~ 4e-4 over any run (the DEM's dt|w| ~ 1e-6 gives 5e-12,
// roundoff). Tested up to dt|w| = 0.1. Free spheres (SphereStore::body == -1) are not touched here.
//
// Engine order, each step (forces at t^n already reduced onto the bodies;
// before the first step: compute sphere forces, then reduce_forces):
//   half_kick(b, dt);                             // v, w_b to n+1/2 (uses F, tau, q at n)
//   drift(b, dt);                                 // x, q to n+1
//   update_members(b, s, History::save);          // member pos (pos_prev = old pos), vel (half step), omega
//   ... engine: free-sphere kick/drift; sphere forces and torques into s.force,
//       s.torque for ALL spheres, skipping pairs with s.body[i] == s.body[k] >= 0 ...
//   reduce_forces(b, s);                          // F_j, tau_j at n+1
//   half_kick(b, dt);                             // v, w_b to n+1 (uses F, tau, q at n+1)
//   update_member_velocities(b, s);               // member vel, omega at n+1
// The engine's own free-sphere kicks and drifts must skip members (body >= 0).
#include <cstddef>

#include "rigid/body_store.hpp"
#include "state/sphere_store.hpp"

namespace dustagg::rigid {

// Body-frame angular acceleration alpha_b = I_b^-1 (tau_b - w_b x I_b w_b)
// for diagonal I_b = moments [rad/s^2].
Vec3 angular_acceleration(const Vec3& moments, const Vec3& omega_b, const Vec3& torque_b);

// Solves w = w0 + h alpha_b(w, torque_b) for w (Newton; the backward-Euler
// half of a midpoint step). *omega_b holds w0 on entry and w on exit. Returns
// the iterations used; implicit_kick_max_iterations means it did not converge
// (the last iterate is kept; see the validity note).
constexpr int implicit_kick_max_iterations = 20;
int solve_implicit_kick(const Vec3& moments, const Vec3& torque_b, double h, Vec3* omega_b);

// Body force F_j = sum F_i and torque about the centre of mass
// tau_j = sum (r_ij x F_i + tau_i), r_ij = x_i - x_j, from s.force and s.torque
// of the members (inertial). Overwrites b.force and b.torque.
void reduce_forces(BodyStore& b, const SphereStore& s);

// Half-kick over dt/2 (translation and implicit-midpoint rotation, see above),
// with b.force, b.torque and b.q as they are. Returns the largest number of
// Newton iterations over the bodies.
int half_kick(BodyStore& b, double dt);
// x += v dt; q <- normalised(q (x) exp_pure(dt/2 w_b)).
void drift(BodyStore& b, double dt);

// Energies [erg], momentum [g cm/s] and angular momentum [g cm^2/s] of the bodies.
double translational_kinetic_energy(const BodyStore& b);  // sum 1/2 M v^2
double rotational_kinetic_energy(const BodyStore& b);     // sum 1/2 w_b . I_b w_b
inline double kinetic_energy(const BodyStore& b) {
  return translational_kinetic_energy(b) + rotational_kinetic_energy(b);
}
Vec3 momentum(const BodyStore& b);
// sum M (x - about) x v + R I_b w_b.
Vec3 angular_momentum(const BodyStore& b, const Vec3& about);

// One complete step of bodies alone, in the engine order above;
// sphere_forces(s) must fill s.force and s.torque of the members at the
// current positions (free spheres are not moved). Returns the most Newton
// iterations used. For tests and as the
// reference of the order; the engine interleaves its free-sphere loop instead.
template <class SphereForces>
int step(BodyStore& b, SphereStore& s, double dt, SphereForces&& sphere_forces) {
  const int first = half_kick(b, dt);
  drift(b, dt);
  update_members(b, s, History::save);
  sphere_forces(s);
  reduce_forces(b, s);
  const int second = half_kick(b, dt);
  update_member_velocities(b, s);
  return first > second ? first : second;
}

}  // namespace dustagg::rigid
