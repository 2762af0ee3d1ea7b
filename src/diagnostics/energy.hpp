#pragma once
// Energy and momentum diagnostics, consistent with the forces actually applied
// (same pairs, same cutoff, same h_min rule, elastic energy k delta^2 / 4 with
// the k the spring uses at this step).
#include <cmath>
#include <cstdint>

#include "core/vec3.hpp"
#include "physics/contact_params.hpp"
#include "physics/paper_contact.hpp"
#include "physics/van_der_waals.hpp"
#include "state/sphere_store.hpp"

namespace dustagg {

struct Diagnostics {
  double kinetic_translational = 0.0;  // [erg]
  double kinetic_rotational = 0.0;     // [erg]
  double potential_vdw = 0.0;          // [erg] (truncated at the cutoff when one is used)
  double potential_elastic = 0.0;      // [erg]
  double potential_spring = 0.0;       // [erg] tangential springs, k_t |xi|^2 / 2 (spring law; set by the engine)
  Vec3 momentum;                       // [g cm/s]
  Vec3 angular_momentum;               // about the origin, orbital + spin [g cm^2/s]
  std::uint32_t contacts = 0;

  double kinetic() const { return kinetic_translational + kinetic_rotational; }
  double potential() const { return potential_vdw + potential_elastic + potential_spring; }
  double total() const { return kinetic() + potential(); }
};

template <class PairSource>
Diagnostics measure(const SphereStore& s, const ContactParams& p, double gap_cutoff, const PairSource& source) {
  Diagnostics d;
  for (std::size_t i = 0; i < s.size(); ++i) {
    d.kinetic_translational += 0.5 * s.mass[i] * norm2(s.vel[i]);
    d.kinetic_rotational += 0.5 * s.inertia[i] * norm2(s.omega[i]);
  }
  d.momentum = s.momentum();
  d.angular_momentum = s.angular_momentum({});
  const bool cohesion = p.cohesion && p.hamaker > 0.0;
  source.for_each_pair(s, [&](std::uint32_t i, std::uint32_t j) {
    const double d2 = norm2(s.pos[j] - s.pos[i]);
    const double dist = std::sqrt(d2);
    const double gap = dist - s.radius[i] - s.radius[j];
    if (gap < 0.0) {
      ++d.contacts;
      const double d2_prev = norm2(s.pos_prev[j] - s.pos_prev[i]);
      d.potential_elastic += elastic_energy(hysteretic_k(p, d2, d2_prev), -gap);
    }
    if (cohesion && gap < gap_cutoff)
      d.potential_vdw += vdw::applied_potential(gap, s.radius[i], s.radius[j], p.hamaker, p.h_min);
  });
  return d;
}

}  // namespace dustagg
