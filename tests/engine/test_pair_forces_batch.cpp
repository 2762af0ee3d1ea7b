// The blocked force loop with batched contacts against the row-at-a-time loop
// it replaced (pass 1, then the row's non-contact sums, then paper_contact()
// for each contact, in partner order): the same sums in the same order, so
// the same forces and torques bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "core/rng.hpp"
#include "experiments/test_aggregates.hpp"
#include "interaction/pair_forces.hpp"
#include "neighbour/all_pairs.hpp"
#include "neighbour/verlet_list.hpp"

using namespace dustagg;

namespace {

// The spring law's reference bookkeeping: each contact's stretch from the
// last call (keyed i << 32 | j), fed to paper_contact() and replaced by what
// it returns; and how many contacts were at the Coulomb cap (|F_t| = mu_s F_el).
struct SpringHistory {
  std::map<std::uint64_t, Vec3> stretch;
  int capped = 0;
};

template <class Source>
PairForceResult row_at_a_time(SphereStore& s, const ContactParams& p, double gap_cutoff, const Source& src,
                              SpringHistory* hist = nullptr) {
  std::map<std::uint64_t, Vec3> next;
  const std::size_t n = s.size();
  PairForceResult res;
  for (auto& f : s.force) f = {};
  for (auto& t : s.torque) t = {};
  std::vector<double> gx(n), gy(n), gz(n), gr(n), fx(n), fy(n), fz(n), touch(n);
  const double a64 = (p.cohesion ? p.hamaker : 0.0) * (64.0 / 6.0);
  for (std::uint32_t i = 0; i < src.rows(); ++i) {
    const auto js = src.row(i);
    const double ri = s.radius[i];
    for (std::size_t k = 0; k < js.size(); ++k) {
      gx[k] = s.pos[js[k]].x;
      gy[k] = s.pos[js[k]].y;
      gz[k] = s.pos[js[k]].z;
      gr[k] = s.radius[js[k]];
    }
    detail::noncontact_row(js.size(), gx.data(), gy.data(), gz.data(), gr.data(), s.pos[i].x, s.pos[i].y,
                           s.pos[i].z, ri, ri * ri * ri, gap_cutoff, p.h_min, a64, fx.data(), fy.data(), fz.data(),
                           touch.data());
    Vec3 fi{};
    for (std::size_t k = 0; k < js.size(); ++k) {
      const Vec3 f{fx[k], fy[k], fz[k]};
      fi += f;
      s.force[js[k]] -= f;
    }
    for (std::size_t k = 0; k < js.size(); ++k) {
      if (touch[k] == 0.0) continue;
      const std::uint32_t j = js[k];
      const Vec3 dx = s.pos[j] - s.pos[i];
      ContactInput in;
      in.d2 = norm2(dx);
      in.d = std::sqrt(in.d2);
      in.n = dx * (1.0 / in.d);
      in.d2_prev = norm2(s.pos_prev[j] - s.pos_prev[i]);
      in.ri = ri;
      in.rj = s.radius[j];
      in.vi = s.vel[i];
      in.vj = s.vel[j];
      in.wi = s.omega[i];
      in.wj = s.omega[j];
      const std::uint64_t key = static_cast<std::uint64_t>(i) << 32 | j;
      if (hist) {
        const auto it = hist->stretch.find(key);
        in.xi = it == hist->stretch.end() ? Vec3{} : it->second;
        in.w = 1.0 / s.mass[i] + 1.0 / s.mass[j];
      }
      const ContactOutput out = paper_contact(p, in);
      fi += out.force_i;
      s.force[j] -= out.force_i;
      s.torque[i] += out.torque_i;
      s.torque[j] += out.torque_j;
      ++res.contacts;
      res.signature += contact_hash(i, j);
      if (hist) {
        next[key] = out.xi;
        const Vec3 ft = out.force_i - in.n * dot(out.force_i, in.n);
        hist->capped += std::abs(norm(ft) - p.mu_s * out.f_elastic) < 1e-9 * norm(ft);
      }
    }
    s.force[i] += fi;
  }
  if (hist) hist->stretch = std::move(next);
  return res;
}

}  // namespace

TEST(PairForcesBatch, EqualsTheRowAtATimeLoopBitForBit) {
  for (int kind : {0, 1}) {
    // compact: ~5 contacts per row, many blocks; porous: unequal radii
    SphereStore a = kind == 0 ? compact_fcc_aggregate(500, 1e-5, 2.25)
                              : porous_ballistic_aggregate(300, MonomerRadii{}, 2.25, 5);
    Rng rng({11});
    for (std::size_t i = 0; i < a.size(); ++i) {
      a.vel[i] = {rng.normal() * 0.1, rng.normal() * 0.1, rng.normal() * 0.1};
      a.omega[i] = Vec3{rng.normal(), rng.normal(), rng.normal()} * 1e3;
      a.pos_prev[i] = a.pos[i] - a.vel[i] * 1e-9 * (i % 3 == 0 ? -1.0 : 1.0);  // approaching and separating pairs
    }
    for (int m = 0; m < 8; ++m) {
      ContactParams p;
      p.cohesion = m & 1;
      p.sliding = m & 2;
      p.rolling = m & 4;
      SphereStore b = a;
      AllPairs all;
      all.update(a);
      const double rc = 4.0 * a.radius[0];
      const PairForceResult ra = compute_pair_forces(a, p, rc, all);
      const PairForceResult rb = row_at_a_time(b, p, rc, all);
      ASSERT_GT(ra.contacts, kind == 0 ? 1000u : 100u);
      EXPECT_EQ(ra.contacts, rb.contacts);
      EXPECT_EQ(ra.signature, rb.signature);
      for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a.force[i], b.force[i]) << "kind " << kind << " switches " << m << " sphere " << i;
        ASSERT_EQ(a.torque[i], b.torque[i]) << "kind " << kind << " switches " << m << " sphere " << i;
      }
    }
  }
}

namespace {
// AllPairs' rows, each in reverse order (or not): a pair source whose partner
// order changes between calls, as a rebuilt neighbour list's may.
struct ReorderedPairs {
  std::vector<std::vector<std::uint32_t>> rows_;
  std::size_t longest = 0;
  ReorderedPairs(const AllPairs& all, bool reverse) {
    for (std::uint32_t i = 0; i < all.rows(); ++i) {
      const auto r = all.row(i);
      rows_.emplace_back(r.begin(), r.end());
      if (reverse) std::reverse(rows_.back().begin(), rows_.back().end());
      longest = std::max(longest, rows_.back().size());
    }
  }
  std::span<const std::uint32_t> row(std::uint32_t i) const { return rows_[i]; }
  std::span<const std::uint32_t> far_row(std::uint32_t) const { return {}; }
  bool has_far() const { return false; }
  std::uint32_t rows() const { return static_cast<std::uint32_t>(rows_.size()); }
  std::size_t longest_row() const { return longest; }
};
}  // namespace

// The spring law's per-contact stretch, as PairForces carries it from call to
// call, against an independent bookkeeping: a map from pair (i, j) to the
// stretch that paper_contact() returned at the last call, fed back as its
// input, with the row-at-a-time summation. Over steps in which the spheres
// move (contacts made and broken) and the partner order of the rows flips,
// forces, torques and every stretch agree bit for bit.
TEST(PairForcesBatch, SpringStretchHistoryEqualsAnIndependentBookkeeping) {
  SphereStore a = porous_ballistic_aggregate(200, MonomerRadii{}, 2.25, 7);
  Rng rng({13});
  for (std::size_t i = 0; i < a.size(); ++i) {
    a.vel[i] = {rng.normal() * 0.3, rng.normal() * 0.3, rng.normal() * 0.3};
    a.omega[i] = Vec3{rng.normal(), rng.normal(), rng.normal()} * 1e4;
  }
  ContactParams p;
  p.sliding_law = SlidingLaw::spring;
  p.dt = 2e-9;  // large, so that stretches reach the cap and contacts change within a few calls
  const double rc = 4.0 * a.radius[0];
  AllPairs all;
  all.update(a);
  PairForces pf;
  SpringHistory hist;  // the reference's stretches
  int made = 0, broken = 0;
  for (int step = 0; step < 20; ++step) {
    const ReorderedPairs src(all, step % 2 == 1);
    SphereStore b = a;
    const PairForceResult ra = pf.compute(a, p, rc, src);
    // reference: row at a time, in the same partner order, its own stretch map
    const std::map<std::uint64_t, Vec3> before = hist.stretch;
    row_at_a_time(b, p, rc, src, &hist);
    for (const auto& [key, xi] : before) broken += hist.stretch.count(key) == 0;
    if (step > 0)
      for (const auto& [key, xi] : hist.stretch) made += before.count(key) == 0;
    EXPECT_EQ(ra.contacts, hist.stretch.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.force[i], b.force[i]) << "step " << step << " sphere " << i;
      ASSERT_EQ(a.torque[i], b.torque[i]) << "step " << step << " sphere " << i;
    }
    for (const auto& [key, xi] : hist.stretch)
      ASSERT_EQ(pf.stretch(static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key)), xi)
          << "step " << step;
    // move on: positions by dt (contacts change), previous positions kept for the hysteresis
    for (std::size_t i = 0; i < a.size(); ++i) {
      a.pos_prev[i] = a.pos[i];
      a.pos[i] += a.vel[i] * p.dt * 100.0;
    }
  }
  // the test covers what it claims
  EXPECT_GT(made, 5);
  EXPECT_GT(broken, 5);
  EXPECT_GT(hist.capped, 5);
}
