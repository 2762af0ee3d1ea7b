#pragma once
// The paper contact model (SPEC section 2) as one pure kernel:
// (parameters, geometry, relative kinematics, history in) -> (force, torques).
//
// For a pair i, j with centre distance d, overlap delta = ri + rj - d and unit
// normal n from i to j, while delta > 0:
//   elastic   F_el = k delta / 2, k = k_in if d < d_prev (approaching), else k_out
//             (compared as squared distances, which needs no square root);
//             pushes i along -n.
//   cohesion  F_vdw(h_min) along +n on i (see van_der_waals.hpp).
//   sliding   kinetic Coulomb friction mu_s F_el along +v_t/|v_t| on i, where
//             v_t = (vj - vi)_perp - wi x r_ai + wj x r_aj is the velocity of j's
//             contact point relative to i's, with each sphere's own lever arm
//             r_ai = n d ri/(ri+rj), r_aj = -n d rj/(ri+rj). (The reference code
//             uses r_ai for both spheres, which is wrong for unequal radii.)
//             SlidingLaw::spring replaces it by a tangential spring (Cundall
//             and Strack 1979): the stretch xi, carried from step to step,
//             is turned into the present tangent plane (length kept) and
//             grows by v_t dt; the force on i is F_s = k_t xi + eta v_t,
//             k_t = k_out / 7, eta = 2 zeta sqrt(k_t m_t) with
//             1/m_t = (1 + 2.5 (d/(ri+rj))^2) (1/m_i + 1/m_j) (contact point
//             of two solid spheres) and zeta the damping ratio whose
//             restitution is the normal one; where |F_s| > mu_s F_el the
//             contact slides: F_s is scaled to mu_s F_el and xi = F_s / k_t.
//             A new contact starts with xi = 0.
//   rolling   torque-only F_r = -mu_r F_el unit((wi - wj) x r_ai):
//             tau_i = r_ai x (F_s + F_r), tau_j = r_aj x (-F_s + F_r).
// The history is the previous centre distance (squared), passed in by the caller
// (dustagg derives it from the previous step's positions, so no per-pair store
// is needed and the neighbour list can be rebuilt at any time).
// Validity: needs dt << contact period so that d_prev tracks the loading branch.
#include <cmath>

#include "core/vec3.hpp"
#include "physics/contact_params.hpp"
#include "physics/van_der_waals.hpp"

namespace dustagg {

struct ContactInput {
  Vec3 n;            // unit normal from i to j
  double d;          // centre distance [cm]
  double d2;         // d^2 as computed from the positions [cm^2]
  double d2_prev;    // squared centre distance at the previous step [cm^2]
  double ri, rj;     // radii [cm]
  Vec3 vi, vj;       // velocities [cm/s]
  Vec3 wi, wj;       // angular velocities [rad/s]
  Vec3 xi;           // spring law: tangential stretch at the previous step [cm] (zero for a new contact)
  double w = 0.0;    // spring law: 1/m_i + 1/m_j [1/g]
};

struct ContactOutput {
  Vec3 force_i;      // force on i [dyn]; the force on j is -force_i
  Vec3 torque_i;     // [dyn cm]
  Vec3 torque_j;     // [dyn cm]
  double f_elastic;  // F_el [dyn]
  double k;          // spring constant used [g/s^2]
  Vec3 xi;           // spring law: the stretch after this step [cm] (zero for the kinetic law)
};

// The spring law's sliding force on i (and the new stretch) for a contact
// with normal n, q = d/(ri+rj), slip velocity v_t and elastic force f_el.
// The batch kernel repeats these operations in this order.
inline void spring_friction(const ContactParams& p, const ContactInput& in, double q, const Vec3& v_t, double f_el,
                            Vec3& f_s, Vec3& xi) {
  const double xn = dot(in.xi, in.n);
  Vec3 x = in.xi - xn * in.n;
  const double a2 = norm2(in.xi), b2 = norm2(x);
  if (b2 > 0.0) x = x * std::sqrt(a2 / b2);
  x = x + v_t * p.dt;
  const double kt = p.k_t(), inv_kt = 1.0 / kt, two_zeta = 2.0 * p.tangential_damping_ratio();
  const double mt = 1.0 / ((1.0 + 2.5 * q * q) * in.w);
  const double eta = two_zeta * std::sqrt(kt * mt);
  Vec3 f = x * kt + v_t * eta;
  const double fmax = p.mu_s * f_el;
  const double f2 = norm2(f);
  if (f2 > fmax * fmax) {
    f = f * (fmax / std::sqrt(f2));
    x = f * inv_kt;
  }
  f_s = f;
  xi = x;
}

// Spring constant of the hysteretic spring for this step.
inline double hysteretic_k(const ContactParams& p, double d2, double d2_prev) {
  return d2 < d2_prev ? p.k_in : p.k_out();
}

// Full contact interaction for an overlapping pair (delta > 0), cohesion included.
inline ContactOutput paper_contact(const ContactParams& p, const ContactInput& in) {
  ContactOutput out{};
  const double s = in.ri + in.rj;
  const double delta = s - in.d;
  out.k = hysteretic_k(p, in.d2, in.d2_prev);
  out.f_elastic = 0.5 * out.k * delta;
  const double f_vdw = p.cohesion ? vdw::force(p.h_min, in.ri, in.rj, p.hamaker) : 0.0;
  out.force_i = (f_vdw - out.f_elastic) * in.n;

  const double q = in.d / s;  // lever arms r_ai = n d ri / s, r_aj = -n d rj / s
  const Vec3 r_ai = in.n * (q * in.ri);
  const Vec3 r_aj = in.n * (-q * in.rj);

  Vec3 f_s{};
  if (p.sliding && p.mu_s > 0.0) {
    const Vec3 dv = in.vj - in.vi;
    const Vec3 v_t = dv - dot(dv, in.n) * in.n - cross(in.wi, r_ai) + cross(in.wj, r_aj);
    if (p.sliding_law == SlidingLaw::spring) {
      spring_friction(p, in, q, v_t, out.f_elastic, f_s, out.xi);
    } else {
      const double vt2 = norm2(v_t);
      if (vt2 > 1e-30) f_s = v_t * (p.mu_s * out.f_elastic / std::sqrt(vt2));
    }
  }
  Vec3 f_r{};
  if (p.rolling && p.mu_r > 0.0) {
    const Vec3 u = cross(in.wi - in.wj, r_ai);
    const double u2 = norm2(u);
    if (u2 > 1e-300) f_r = u * (-p.mu_r * out.f_elastic / std::sqrt(u2));
  }
  out.force_i += f_s;
  out.torque_i = cross(r_ai, f_s + f_r);
  out.torque_j = cross(r_aj, f_r - f_s);
  return out;
}

// Elastic energy consistent with F = k delta / 2: k delta^2 / 4 [erg].
inline double elastic_energy(double k, double delta) { return 0.25 * k * delta * delta; }

}  // namespace dustagg
