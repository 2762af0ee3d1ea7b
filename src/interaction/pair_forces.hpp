#pragma once
// The force loop: sums the paper contact model over the pairs that a pair
// source (AllPairs or VerletList) offers, row by row (the partners j > i of
// each sphere i). Pairs whose surface gap is at or beyond gap_cutoff are
// skipped exactly here, so the result does not depend on when a neighbour
// list was built; for the exact path pass gap_cutoff = +infinity.
//
// Rows are processed in blocks of consecutive rows. For each row of a block,
// pass 1 is branch-free over all partners and vectorises: distances, contact
// flags and the non-contact van der Waals force F(max(gap, h_min)) / d * dx
// (zero for overlapping pairs); the overlapping pairs are then listed and
// their inputs gathered into a structure-of-arrays batch. Pass 2 evaluates
// the full contact kernel for the whole block's batch in one vectorised loop
// (contact_batch in paper_contact_batch.hpp: the same arithmetic as paper_contact(), bit for
// bit). Pass 3 accumulates, row by row in partner order, first the
// non-contact forces, then the contacts' forces and torques: exactly the
// order of summation of a row-at-a-time loop, so results are bit-identical
// run to run and whatever the block size.
//
// With the spring law of the sliding friction (SlidingLaw::spring) each
// contact carries a tangential stretch from one call to the next: kept here
// per pair (i, j), for the pairs in contact at the last call (a pair that
// loses contact forgets it). One call is one time step; clear_history()
// forgets every stretch (after the sphere set was edited). The stretches are
// a flat list in the order the contacts were summed (rows ascending, each
// row's contacts together), so a row's previous stretches are found by a
// cursor that only moves forward and a short scan: no allocation per step.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <stdexcept>
#include <vector>

#include "core/byte_stream.hpp"
#include "physics/contact_params.hpp"
#include "physics/paper_contact.hpp"
#include "physics/paper_contact_batch.hpp"
#include "physics/van_der_waals.hpp"
#include "state/sphere_store.hpp"

namespace dustagg {

inline constexpr double no_cutoff = std::numeric_limits<double>::infinity();

struct PairForceResult {
  std::uint32_t contacts = 0;   // pairs with overlap > 0
  std::uint64_t signature = 0;  // order-independent hash of the set of overlapping pairs
};

// Four doubles in one vector register (x, y, z, 0): the force loop keeps its
// per-sphere sums in these, so that each scatter to a partner is one vector
// load, add and store instead of three scalar ones. Lane for lane the same
// additions in the same order as on Vec3, so the sums are the same bit for bit.
using Acc4 = double __attribute__((vector_size(32)));

// Pair (i, j) as one key, i in the high word: ordered by row, then partner.
inline std::uint64_t pair_key(std::uint32_t i, std::uint32_t j) { return static_cast<std::uint64_t>(i) << 32 | j; }

// Hash of one contact (i < j); summed (mod 2^64) over contacts it identifies
// the contact set, so that a contact made and another broken in the same
// step still change it.
inline std::uint64_t contact_hash(std::uint32_t i, std::uint32_t j) {
  std::uint64_t z = pair_key(i, j) + 0x9e3779b97f4a7c15ULL;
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
  // Spring law: elastic energy of the contacts' stretches, k_t |xi|^2 / 2 summed [erg].
  double spring_energy(const ContactParams& p) const {
    double e = 0.0;
    for (const Stretch& x : stretch_) e += norm2(x.xi);
    return 0.5 * p.k_t() * e;
  }
  // Spring law: forget every contact's stretch.
  void clear_history() { stretch_.clear(); }
  // What the next call carries over from the last ones (the far pairs'
  // forces at their last refresh, the spring law's stretches), bit for bit
  // (integrator/engine.hpp, Engine::save_state); the rest is scratch.
  void save_state(ByteWriter& w) const {
    w.put(far_force_);
    w.put(stretch_);
  }
  void restore_state(ByteReader& r) {
    r.get(far_force_);
    r.get(stretch_);
  }
  // Spring law: the stretch of pair (i, j), i < j, after the last call (zero if not in contact).
  Vec3 stretch(std::uint32_t i, std::uint32_t j) const {
    for (const Stretch& x : stretch_)
      if (x.key == pair_key(i, j)) return x.xi;
    return Vec3{};
  }

 private:
  // Partners per block at most (unless one row is longer): the block's
  // per-partner arrays stay in L1. A block is also closed once it holds
  // block_contacts contacts, enough to fill the vector lanes.
  static constexpr std::size_t block_partners = 512;
  static constexpr std::size_t block_contacts = 64;

  // (spring: also size the spring law's batch)
  void pack(const SphereStore& s, std::size_t longest_row, bool spring);
  // Pass 1 of row i into fx_.. at offset off.
  void stage(std::uint32_t i, std::span<const std::uint32_t> partners, const ContactParams& p, double gap_cutoff,
             std::size_t off);
  // Lists the contacts of the row staged at off and gathers their inputs into
  // the batch from entry nc on; returns the new batch size.
  // (Spring: also gathers the spring law's state; a template parameter, so
  // that the kinetic law's loops carry no test of it.)
  template <bool Spring>
  std::size_t list_contacts(std::uint32_t i, std::span<const std::uint32_t> partners, const SphereStore& s,
                            std::size_t off, std::size_t nc);
  // Passes 2 and 3 for the block's rows; empties the block.
  template <bool Spring>
  void flush(const ContactParams& p, std::size_t nc, PairForceResult& res);
  template <bool Spring, class PairSource>
  void contact_rows(const SphereStore& s, const ContactParams& p, double gap_cutoff, const PairSource& source,
                    std::uint32_t rows, PairForceResult& res);
  // A far row (no contacts possible): pass 1 and the non-contact sums.
  void far_row(std::uint32_t i, std::span<const std::uint32_t> partners, const ContactParams& p, double gap_cutoff,
               Acc4* force);
  // Pass 3's non-contact part for a row staged at off: subtracts each
  // partner's force from force[j] in partner order and returns their sum (the force on i) in fi.
  // (An out-parameter: a vector return value would depend on the target's ABI.)
  void sum_noncontact(const std::uint32_t* js, std::size_t m, std::size_t off, Acc4* force, Acc4& fi) const;

  struct Packed {
    double x, y, z, r;
  };
  static_assert(sizeof(Packed) == sizeof(Acc4));
  struct BlockRow {
    std::uint32_t i;
    const std::uint32_t* js;
    std::size_t m, off;  // partners, offset in fx_..
    std::size_t c0, c1;  // contacts [c0, c1) of the batch
  };

  std::vector<Packed> packed_;                    // per sphere, one 32-byte load per partner
  std::vector<double> gx_, gy_, gz_, gr_;         // partners of the current row, gathered
  std::vector<double> fx_, fy_, fz_;              // per partner of the block's rows
  std::vector<double> touch_;                     // 1 where the pair overlaps
  std::vector<std::uint32_t> contact_idx_;        // partners of the current row that overlap
  std::vector<double> batch_;                     // the contacts' inputs and outputs, in chunks (contact_batch)
  std::vector<std::uint32_t> batch_j_;            // partner j of each batch entry
  std::size_t block_cap_ = 0, batch_cap_ = 0;
  std::vector<BlockRow> block_;
  std::vector<Acc4> far_force_;                   // forces of the far pairs at their last refresh
  std::vector<Acc4> force_, torque_;              // the sums, copied to the store at the end
  struct Stretch {
    std::uint64_t key;  // pair_key(i, j)
    Vec3 xi;
  };
  // Spring law: the stretch of each contact of the last call, rows ascending
  // (contacts of one row together, in the row's partner order then).
  std::vector<Stretch> stretch_, stretch_next_;
  std::size_t cursor_ = 0;  // first entry of stretch_ whose row is not below the row being listed
  // The stretch of contact (i, j) at the last call, zero if it was not in
  // contact; rows must be asked for in ascending order within one call.
  Vec3 previous_stretch(std::uint32_t i, std::uint32_t j) {
    const std::size_t n = stretch_.size();
    while (cursor_ < n && (stretch_[cursor_].key >> 32) < i) ++cursor_;
    const std::uint64_t key = pair_key(i, j);
    for (std::size_t k = cursor_; k < n && (stretch_[k].key >> 32) == i; ++k)
      if (stretch_[k].key == key) return stretch_[k].xi;
    return Vec3{};
  }
  std::vector<double> spring_batch_;                    // spring law: the batch's stretches, in chunks (contact_batch)
};

// Convenience for one-off evaluations (tests, studies).
template <class PairSource>
PairForceResult compute_pair_forces(SphereStore& s, const ContactParams& p, double gap_cutoff,
                                    const PairSource& source) {
  PairForces k;
  return k.compute(s, p, gap_cutoff, source);
}

inline void PairForces::pack(const SphereStore& s, std::size_t longest_row, bool spring) {
  const std::size_t n = s.size();
  packed_.resize(n);
  for (std::size_t i = 0; i < n; ++i) packed_[i] = {s.pos[i].x, s.pos[i].y, s.pos[i].z, s.radius[i]};
  if (gx_.size() < longest_row) {
    for (auto* v : {&gx_, &gy_, &gz_, &gr_}) v->resize(longest_row);
    contact_idx_.resize(longest_row + 1);
  }
  const std::size_t cap = std::max(longest_row, block_partners);
  if (block_cap_ < cap) {
    block_cap_ = cap;
    for (auto* v : {&fx_, &fy_, &fz_, &touch_}) v->resize(cap);
  }
  // contacts in a block: fewer than block_contacts before its last row, plus that row's, plus padding
  const std::size_t chunks = (block_contacts + longest_row) / contact_batch::lanes + 1;
  if (batch_cap_ < chunks * contact_batch::lanes) {
    batch_cap_ = chunks * contact_batch::lanes;
    batch_.assign(chunks * contact_batch::chunk_size, 0.0);
    batch_j_.resize(batch_cap_);
  }
  if (spring && spring_batch_.size() != batch_cap_ / contact_batch::lanes * contact_batch::spring_chunk_size) {
    spring_batch_.assign(batch_cap_ / contact_batch::lanes * contact_batch::spring_chunk_size, 0.0);
  }
}

inline void PairForces::stage(std::uint32_t i, std::span<const std::uint32_t> partners, const ContactParams& p,
                              double gap_cutoff, std::size_t off) {
  const std::uint32_t* __restrict js = partners.data();
  const std::size_t m = partners.size();
  const Packed* __restrict packed = packed_.data();
  double* __restrict gx = gx_.data();
  double* __restrict gy = gy_.data();
  double* __restrict gz = gz_.data();
  double* __restrict gr = gr_.data();
  // Without cohesion only contacts matter: a zero Hamaker constant zeroes pass 1's force.
  const double a64 = (p.cohesion ? p.hamaker : 0.0) * (64.0 / 6.0);
  const Packed pi = packed[i];
  const double ri = pi.r, ri3 = ri * ri * ri;
  // pass 0: gather the partners into contiguous arrays (the vectoriser
  // will not emit gathers on every target, and measured slower with them):
  // four partners' (x, y, z, r) at a time, as four vector loads transposed
  std::size_t k0 = 0;
  for (; k0 + 4 <= m; k0 += 4) {
    Acc4 q0, q1, q2, q3;
    std::memcpy(&q0, &packed[js[k0]], sizeof q0);
    std::memcpy(&q1, &packed[js[k0 + 1]], sizeof q1);
    std::memcpy(&q2, &packed[js[k0 + 2]], sizeof q2);
    std::memcpy(&q3, &packed[js[k0 + 3]], sizeof q3);
    const Acc4 t0 = __builtin_shufflevector(q0, q1, 0, 4, 2, 6);  // x0 x1 z0 z1
    const Acc4 t1 = __builtin_shufflevector(q0, q1, 1, 5, 3, 7);  // y0 y1 r0 r1
    const Acc4 t2 = __builtin_shufflevector(q2, q3, 0, 4, 2, 6);
    const Acc4 t3 = __builtin_shufflevector(q2, q3, 1, 5, 3, 7);
    const Acc4 X = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
    const Acc4 Z = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
    const Acc4 Y = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
    const Acc4 R = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
    std::memcpy(gx + k0, &X, sizeof X);
    std::memcpy(gy + k0, &Y, sizeof Y);
    std::memcpy(gz + k0, &Z, sizeof Z);
    std::memcpy(gr + k0, &R, sizeof R);
  }
  for (std::size_t k = k0; k < m; ++k) {
    const Packed q = packed[js[k]];
    gx[k] = q.x;
    gy[k] = q.y;
    gz[k] = q.z;
    gr[k] = q.r;
  }
  // pass 1: branch-free, vectorisable
  detail::noncontact_row(m, gx, gy, gz, gr, pi.x, pi.y, pi.z, ri, ri3, gap_cutoff, p.h_min, a64, fx_.data() + off,
                         fy_.data() + off, fz_.data() + off, touch_.data() + off);
}

template <bool Spring>
inline std::size_t PairForces::list_contacts(std::uint32_t i, std::span<const std::uint32_t> partners,
                                             const SphereStore& s, std::size_t off, std::size_t nc) {
  const std::size_t m = partners.size();
  const double* __restrict touch = touch_.data() + off;
  std::uint32_t* __restrict cidx = contact_idx_.data();
  std::size_t n = 0;
  for (std::size_t k = 0; k < m; ++k) {  // branch-free listing
    cidx[n] = static_cast<std::uint32_t>(k);
    n += touch[k] != 0.0;
  }
  if (n == 0) return nc;
  const Packed pi = packed_[i];
  const Vec3 pp = s.pos_prev[i], vi = s.vel[i], wi = s.omega[i];
  using namespace contact_batch;
  for (std::size_t c = 0; c < n; ++c, ++nc) {
    const std::size_t k = cidx[c];
    const std::uint32_t j = partners[k];
    const Packed pj = packed_[j];
    // as paper_contact()'s caller would: x_j - x_i, |x_j - x_i|^2 at the previous step, v_j - v_i
    const Vec3 dv = s.vel[j] - vi;
    const Vec3 wj = s.omega[j];
    double* q = batch_.data() + at(nc, DX);  // field f of this contact at q[f * lanes]
    q[DX * lanes] = pj.x - pi.x;
    q[DY * lanes] = pj.y - pi.y;
    q[DZ * lanes] = pj.z - pi.z;
    q[D2P * lanes] = norm2(s.pos_prev[j] - pp);
    q[RI * lanes] = pi.r;
    q[RJ * lanes] = pj.r;
    q[DVX * lanes] = dv.x;
    q[DVY * lanes] = dv.y;
    q[DVZ * lanes] = dv.z;
    q[WIX * lanes] = wi.x;
    q[WIY * lanes] = wi.y;
    q[WIZ * lanes] = wi.z;
    q[WJX * lanes] = wj.x;
    q[WJY * lanes] = wj.y;
    q[WJZ * lanes] = wj.z;
    if constexpr (Spring) {
      const Vec3 xi = previous_stretch(i, j);
      double* g = spring_batch_.data() + at(nc, XIX);
      g[XIX * lanes] = xi.x;
      g[XIY * lanes] = xi.y;
      g[XIZ * lanes] = xi.z;
      g[W * lanes] = 1.0 / s.mass[i] + 1.0 / s.mass[j];
    }
    batch_j_[nc] = j;
  }
  return nc;
}

template <bool Spring>
inline void PairForces::flush(const ContactParams& p, std::size_t nc, PairForceResult& res) {
  using namespace contact_batch;
  double* b = batch_.data();
  if (nc > 0) {
    // pad the last chunk with copies of the last contact (results unused)
    const std::size_t padded = (nc + lanes - 1) / lanes * lanes;
    for (std::size_t c = nc; c < padded; ++c)
      for (std::size_t f = 0; f < n_inputs; ++f) b[at(c, Field(f))] = b[at(nc - 1, Field(f))];
    if constexpr (Spring) {
      double* g = spring_batch_.data();
      for (std::size_t c = nc; c < padded; ++c)
        for (std::size_t f = 0; f < n_spring_inputs; ++f) g[at(c, SpringField(f))] = g[at(nc - 1, SpringField(f))];
    }
    evaluate(p, b, padded / lanes, Spring ? spring_batch_.data() : nullptr);
  }
  // pass 3: accumulate row by row, in partner order
  Acc4* force = force_.data();
  Acc4* torque = torque_.data();
  for (const BlockRow& r : block_) {
    Acc4 fi;
    sum_noncontact(r.js, r.m, r.off, force, fi);
    for (std::size_t c = r.c0; c < r.c1; ++c) {
      const std::uint32_t j = batch_j_[c];
      const double* q = b + at(c, FX) - FX * lanes;  // field f of this contact at q[f * lanes]
      const Acc4 f{q[FX * lanes], q[FY * lanes], q[FZ * lanes], 0.0};
      fi += f;
      force[j] -= f;
      torque[r.i] += Acc4{q[TIX * lanes], q[TIY * lanes], q[TIZ * lanes], 0.0};
      torque[j] += Acc4{q[TJX * lanes], q[TJY * lanes], q[TJZ * lanes], 0.0};
      res.signature += contact_hash(r.i, j);
      if constexpr (Spring) {
        const double* g = spring_batch_.data() + at(c, XNX) - XNX * lanes;
        stretch_next_.push_back({pair_key(r.i, j), {g[XNX * lanes], g[XNY * lanes], g[XNZ * lanes]}});
      }
    }
    res.contacts += static_cast<std::uint32_t>(r.c1 - r.c0);
    force[r.i] += fi;
  }
  block_.clear();
}

inline void PairForces::far_row(std::uint32_t i, std::span<const std::uint32_t> partners, const ContactParams& p,
                                double gap_cutoff, Acc4* force) {
  stage(i, partners, p, gap_cutoff, 0);
  Acc4 fi;
  sum_noncontact(partners.data(), partners.size(), 0, force, fi);
  force[i] += fi;
}

inline void PairForces::sum_noncontact(const std::uint32_t* __restrict js, std::size_t m, std::size_t off,
                                       Acc4* force, Acc4& fi) const {
  const double* __restrict fx = fx_.data() + off;
  const double* __restrict fy = fy_.data() + off;
  const double* __restrict fz = fz_.data() + off;
  fi = Acc4{};
  for (std::size_t k = 0; k < m; ++k) {  // zero for contacts: branch-free
    const Acc4 f{fx[k], fy[k], fz[k], 0.0};
    fi += f;
    force[js[k]] -= f;
  }
}

template <bool Spring, class PairSource>
void PairForces::contact_rows(const SphereStore& s, const ContactParams& p, double gap_cutoff,
                              const PairSource& source, std::uint32_t rows, PairForceResult& res) {
  block_.clear();
  std::size_t off = 0, nc = 0;
  for (std::uint32_t i = 0; i < rows; ++i) {
    const std::span<const std::uint32_t> partners = source.row(i);
    if (!block_.empty() && (off + partners.size() > block_cap_ || nc >= block_contacts)) {
      flush<Spring>(p, nc, res);
      off = nc = 0;
    }
    stage(i, partners, p, gap_cutoff, off);
    const std::size_t c0 = nc;
    nc = list_contacts<Spring>(i, partners, s, off, nc);
    block_.push_back({i, partners.data(), partners.size(), off, c0, nc});
    off += partners.size();
  }
  flush<Spring>(p, nc, res);
}

template <class PairSource>
PairForceResult PairForces::compute(SphereStore& s, const ContactParams& p, double gap_cutoff,
                                    const PairSource& source, bool refresh_far) {
  const std::size_t n = s.size();
  PairForceResult res;
  // a source not updated for this sphere set would silently drop pairs
  if (n >= 2 && source.rows() != n) throw std::logic_error("PairForces: pair source not built for this sphere set");
  const bool spring = p.sliding_law == SlidingLaw::spring;
  pack(s, source.longest_row(), spring);
  if (spring) {
    stretch_next_.clear();
    cursor_ = 0;
  }
  const std::uint32_t rows = n < 2 ? 0 : source.rows();
  if (source.has_far()) {
    if (refresh_far || far_force_.size() != n) {
      far_force_.assign(n, Acc4{});
      for (std::uint32_t i = 0; i < rows; ++i) far_row(i, source.far_row(i), p, gap_cutoff, far_force_.data());
    }
    force_ = far_force_;
  } else {
    force_.assign(n, Acc4{});
  }
  torque_.assign(n, Acc4{});
  if (spring) contact_rows<true>(s, p, gap_cutoff, source, rows, res);
  else contact_rows<false>(s, p, gap_cutoff, source, rows, res);
  if (spring) stretch_.swap(stretch_next_);
  s.force.resize(n);
  s.torque.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.force[i] = {force_[i][0], force_[i][1], force_[i][2]};
    s.torque[i] = {torque_[i][0], torque_[i][1], torque_[i][2]};
  }
  return res;
}

}  // namespace dustagg
