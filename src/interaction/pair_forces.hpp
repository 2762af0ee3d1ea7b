#pragma once
// The force loop: sums the paper contact model over the pairs a pair source
// (AllPairs or VerletList) offers. Pairs whose surface gap is at or beyond
// gap_cutoff are skipped exactly here, so the result does not depend on when a
// neighbour list was built. For the exact path pass gap_cutoff = +infinity.
#include <cmath>
#include <cstdint>
#include <limits>

#include "physics/contact_params.hpp"
#include "physics/paper_contact.hpp"
#include "physics/van_der_waals.hpp"
#include "state/sphere_store.hpp"

namespace dustagg {

struct PairForceResult {
  std::uint32_t contacts = 0;  // pairs with overlap > 0
};

template <class PairSource>
PairForceResult compute_pair_forces(SphereStore& s, const ContactParams& p, double gap_cutoff,
                                    const PairSource& source) {
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n; ++i) {
    s.force[i] = {};
    s.torque[i] = {};
  }
  PairForceResult res;
  const bool cohesion = p.cohesion && p.hamaker > 0.0;
  const double A = p.hamaker;
  const double h_min = p.h_min;
  Vec3* __restrict force = s.force.data();
  Vec3* __restrict torque = s.torque.data();
  const Vec3* pos = s.pos.data();
  const double* rad = s.radius.data();

  source.for_each_pair(s, [&](std::uint32_t i, std::uint32_t j) {
    const Vec3 dx = pos[j] - pos[i];
    const double d2 = norm2(dx);
    const double sum_r = rad[i] + rad[j];
    if (d2 >= sum_r * sum_r) {  // no overlap: cohesion only
      if (!cohesion) return;
      const double lim = sum_r + gap_cutoff;
      if (d2 >= lim * lim) return;
      const double d = std::sqrt(d2);
      const double f = vdw::applied_force(d - sum_r, rad[i], rad[j], A, h_min) / d;
      const Vec3 fv = dx * f;
      force[i] += fv;
      force[j] -= fv;
      return;
    }
    const double d = std::sqrt(d2);
    ContactInput in;
    in.n = dx / d;
    in.d = d;
    in.d_prev = norm(s.pos_prev[j] - s.pos_prev[i]);
    in.ri = rad[i];
    in.rj = rad[j];
    in.vi = s.vel[i];
    in.vj = s.vel[j];
    in.wi = s.omega[i];
    in.wj = s.omega[j];
    const ContactOutput out = paper_contact(p, in);
    force[i] += out.force_i;
    force[j] -= out.force_i;
    torque[i] += out.torque_i;
    torque[j] += out.torque_j;
    ++res.contacts;
  });
  return res;
}

inline constexpr double no_cutoff = std::numeric_limits<double>::infinity();

}  // namespace dustagg
