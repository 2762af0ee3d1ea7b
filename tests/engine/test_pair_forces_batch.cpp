// The blocked force loop with batched contacts against the row-at-a-time loop
// it replaced (pass 1, then the row's non-contact sums, then paper_contact()
// for each contact, in partner order): the same sums in the same order, so
// the same forces and torques bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "experiments/test_aggregates.hpp"
#include "interaction/pair_forces.hpp"
#include "neighbour/all_pairs.hpp"
#include "neighbour/verlet_list.hpp"

using namespace dustagg;

namespace {

PairForceResult row_at_a_time(SphereStore& s, const ContactParams& p, double gap_cutoff, const AllPairs& src) {
  const std::size_t n = s.size();
  PairForceResult res;
  for (auto& f : s.force) f = {};
  for (auto& t : s.torque) t = {};
  std::vector<double> gx(n), gy(n), gz(n), gr(n), fx(n), fy(n), fz(n), touch(n);
  const double a64 = (p.cohesion ? p.hamaker : 0.0) * (64.0 / 6.0);
  for (std::uint32_t i = 0; i + 1 < n; ++i) {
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
      const ContactOutput out = paper_contact(p, in);
      fi += out.force_i;
      s.force[j] -= out.force_i;
      s.torque[i] += out.torque_i;
      s.torque[j] += out.torque_j;
      ++res.contacts;
      res.signature += contact_hash(i, j);
    }
    s.force[i] += fi;
  }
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
