#pragma once
// The force loop: sums the paper contact model over the pairs that a pair
// source (AllPairs or VerletList) offers, row by row (the partners j > i of
// each sphere i). Pairs whose surface gap is at or beyond gap_cutoff are
// skipped exactly here, so the result does not depend on when a neighbour
// list was built; for the exact path pass gap_cutoff = +infinity.
//
// Each row runs in three passes. Pass 1 is branch-free over all partners and
// vectorises: distances, contact flags and the non-contact van der Waals
// force F(max(gap, h_min)) / d * dx (zero for overlapping pairs). Pass 2
// accumulates those in partner order, branch-free, and lists the overlapping
// pairs; pass 3 evaluates the full contact kernel (paper_contact.hpp) for
// them, in partner order. Summation order is fixed by the row order, so
// results are bit-identical run to run.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "physics/contact_params.hpp"
#include "physics/paper_contact.hpp"
#include "physics/van_der_waals.hpp"
#include "state/sphere_store.hpp"

namespace dustagg {

inline constexpr double no_cutoff = std::numeric_limits<double>::infinity();

struct PairForceResult {
  std::uint32_t contacts = 0;   // pairs with overlap > 0
  std::uint64_t signature = 0;  // order-independent hash of the set of overlapping pairs
};

// Hash of one contact (i < j); summed (mod 2^64) over contacts it identifies
// the contact set, so that a contact made and another broken in the same
// step still change it.
inline std::uint64_t contact_hash(std::uint32_t i, std::uint32_t j) {
  std::uint64_t z = (static_cast<std::uint64_t>(i) << 32 | j) + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

namespace detail {
// Pass 1 of a row: for partners k (gathered coordinates gx.., radii gr),
// the non-contact vdW force on i, F(max(gap, h_min)) / d * (x_k - x_i), zero
// beyond the cutoff or in contact, and touch[k] = 1 for overlapping pairs.
// A separate function with restrict-qualified arguments, so that it vectorises.
inline void noncontact_row(std::size_t m, const double* __restrict gx, const double* __restrict gy,
                           const double* __restrict gz, const double* __restrict gr, double xi, double yi, double zi, double ri, double ri3, double gap_cutoff, double h_min,
                           double a64, double* __restrict fx, double* __restrict fy, double* __restrict fz,
                           double* __restrict touch) {
  for (std::size_t k = 0; k < m; ++k) {
    const double dx = gx[k] - xi, dy = gy[k] - yi, dz = gz[k] - zi;
    const double d2 = dx * dx + dy * dy + dz * dz;
    const double sr = ri + gr[k];
    const double lim = sr + gap_cutoff;
    const bool contact = d2 < sr * sr;
    const bool active = !contact & (d2 < lim * lim);
    const double d = std::sqrt(d2);
    const double h = std::max(d - sr, h_min);
    // vdw::force(h, ri, rj, A) / d, written out for the vectoriser (a64 = A 64/6)
    const double d1 = h * (h + 2.0 * sr);
    const double dd2 = d1 + 4.0 * ri * gr[k];
    const double rj3 = gr[k] * gr[k] * gr[k];
    const double c = a64 * (ri3 * rj3) * (h + sr) / (d1 * d1 * dd2 * dd2 * d);
    const double cc = active ? c : 0.0;
    fx[k] = cc * dx;
    fy[k] = cc * dy;
    fz[k] = cc * dz;
    touch[k] = contact ? 1.0 : 0.0;
  }
}
}  // namespace detail

class PairForces {
 public:
  // refresh_far: recompute the far pairs' forces (sources with a near/far
  // split); otherwise the far forces of the last refresh are reused. The first
  // call always computes them.
  template <class PairSource>
  PairForceResult compute(SphereStore& s, const ContactParams& p, double gap_cutoff, const PairSource& source,
                          bool refresh_far = true);

 private:
  void pack(const SphereStore& s, std::size_t longest_row);
  template <bool Contacts>
  void row(std::uint32_t i, std::span<const std::uint32_t> partners, SphereStore& s, const ContactParams& p,
           double gap_cutoff, Vec3* force, PairForceResult& res);
  struct Packed {
    double x, y, z, r;
  };
  std::vector<Packed> packed_;                    // per sphere, one 32-byte load per partner
  std::vector<double> gx_, gy_, gz_, gr_;         // partners of the current row, gathered
  std::vector<double> fx_, fy_, fz_;              // per partner of the current row
  std::vector<double> touch_;                     // 1 where the pair overlaps
  std::vector<std::uint32_t> contact_idx_;        // partners of the current row that overlap
  std::vector<Vec3> far_force_;                   // forces of the far pairs at their last refresh
};

// Convenience for one-off evaluations (tests, studies).
template <class PairSource>
PairForceResult compute_pair_forces(SphereStore& s, const ContactParams& p, double gap_cutoff,
                                    const PairSource& source) {
  PairForces k;
  return k.compute(s, p, gap_cutoff, source);
}

inline void PairForces::pack(const SphereStore& s, std::size_t longest_row) {
  const std::size_t n = s.size();
  packed_.resize(n);
  for (std::size_t i = 0; i < n; ++i) packed_[i] = {s.pos[i].x, s.pos[i].y, s.pos[i].z, s.radius[i]};
  if (fx_.size() < longest_row) {
    for (auto* v : {&gx_, &gy_, &gz_, &gr_}) v->resize(longest_row);
    fx_.resize(longest_row);
    fy_.resize(longest_row);
    fz_.resize(longest_row);
    touch_.resize(longest_row);
    contact_idx_.resize(longest_row + 1);
  }
}

// One row: the partners j of sphere i; forces summed into `force`, in partner
// order. Contacts = false for far rows, which cannot hold a contact.
template <bool Contacts>
void PairForces::row(std::uint32_t i, std::span<const std::uint32_t> partners, SphereStore& s, const ContactParams& p,
                     double gap_cutoff, Vec3* force, PairForceResult& res) {
  const std::uint32_t* __restrict js = partners.data();
  const std::size_t m = partners.size();
  const Packed* __restrict packed = packed_.data();
  double* __restrict gx = gx_.data();
  double* __restrict gy = gy_.data();
  double* __restrict gz = gz_.data();
  double* __restrict gr = gr_.data();
  double* __restrict fx = fx_.data();
  double* __restrict fy = fy_.data();
  double* __restrict fz = fz_.data();
  double* __restrict touch = touch_.data();
  // Without cohesion only contacts matter: a zero Hamaker constant zeroes pass 1's force.
  const double a64 = (p.cohesion ? p.hamaker : 0.0) * (64.0 / 6.0);
  const Packed pi = packed[i];
  const double xi = pi.x, yi = pi.y, zi = pi.z, ri = pi.r, ri3 = ri * ri * ri;
  // pass 0: gather the partners into contiguous arrays (the vectoriser
  // will not emit gathers on every target, and measured slower with them)
  for (std::size_t k = 0; k < m; ++k) {
    const Packed q = packed[js[k]];
    gx[k] = q.x;
    gy[k] = q.y;
    gz[k] = q.z;
    gr[k] = q.r;
  }
  // pass 1: branch-free, vectorisable
  detail::noncontact_row(m, gx, gy, gz, gr, xi, yi, zi, ri, ri3, gap_cutoff, p.h_min, a64, fx, fy, fz, touch);
  // pass 2: accumulate the non-contact forces in partner order, branch-free
  // (fx.. are zero for contacts), listing the contacts on the way
  Vec3 fi{};
  std::size_t nc = 0;
  std::uint32_t* __restrict cidx = contact_idx_.data();
  for (std::size_t k = 0; k < m; ++k) {
    const Vec3 f{fx[k], fy[k], fz[k]};
    fi += f;
    force[js[k]] -= f;
    if constexpr (Contacts) {  // far rows hold no contacts: nothing to list
      cidx[nc] = static_cast<std::uint32_t>(k);
      nc += touch[k] != 0.0;
    }
  }
  // pass 3: the full kernel for the few contacts, in partner order
  if constexpr (Contacts) {
    for (std::size_t c = 0; c < nc; ++c) {
      const std::size_t k = cidx[c];
      const std::uint32_t j = js[k];
      const Vec3 dx = s.pos[j] - s.pos[i];
      ContactInput in;
      in.d2 = norm2(dx);
      in.d = std::sqrt(in.d2);
      in.n = dx * (1.0 / in.d);
      in.d2_prev = norm2(s.pos_prev[j] - s.pos_prev[i]);
      in.ri = ri;
      in.rj = gr[k];
      in.vi = s.vel[i];
      in.vj = s.vel[j];
      in.wi = s.omega[i];
      in.wj = s.omega[j];
      const ContactOutput out = paper_contact(p, in);
      fi += out.force_i;
      force[j] -= out.force_i;
      s.torque[i] += out.torque_i;
      s.torque[j] += out.torque_j;
      ++res.contacts;
      res.signature += contact_hash(i, j);
    }
  }
  force[i] += fi;
}

template <class PairSource>
PairForceResult PairForces::compute(SphereStore& s, const ContactParams& p, double gap_cutoff,
                                    const PairSource& source, bool refresh_far) {
  const std::size_t n = s.size();
  PairForceResult res;
  pack(s, source.longest_row());
  const std::uint32_t rows = n < 2 ? 0 : source.rows();
  if (source.has_far()) {
    if (refresh_far || far_force_.size() != n) {
      far_force_.assign(n, Vec3{});
      for (std::uint32_t i = 0; i < rows; ++i)
        row<false>(i, source.far_row(i), s, p, gap_cutoff, far_force_.data(), res);
    }
    s.force = far_force_;
  } else {
    for (auto& f : s.force) f = {};
  }
  for (auto& t : s.torque) t = {};
  for (std::uint32_t i = 0; i < rows; ++i) row<true>(i, source.row(i), s, p, gap_cutoff, s.force.data(), res);
  return res;
}

}  // namespace dustagg
