// The engine with rigid bodies (integrator/engine.hpp): intra-body pairs
// are never offered to the force loop, the free-sphere path is unchanged
// bit for bit, and the diagnostics count a body's energy through its members.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <set>
#include <utility>

#include "experiments/test_aggregates.hpp"
#include "growth/welding.hpp"
#include "integrator/engine.hpp"
#include "integrator/engine_config.hpp"
#include "interaction/pair_forces.hpp"
#include "neighbour/all_pairs.hpp"
#include "neighbour/verlet_list.hpp"
#include "rigid/rigid_integrator.hpp"

using namespace dustagg;

namespace {

// A porous aggregate with small random velocities (as bench_engine does).
SphereStore moving_aggregate(std::size_t n, std::uint64_t seed) {
  SphereStore s = porous_ballistic_aggregate(n, MonomerRadii{}, 2.25, seed);
  Rng rng({7});
  for (auto& v : s.vel) v = {rng.normal() * 0.1, rng.normal() * 0.1, rng.normal() * 0.1};
  return s;
}

// Bodies 0..2 of 8 consecutive spheres each (a ballistic aggregate's
// consecutive spheres touch, so each body holds contacts and close pairs),
// the rest free.
void label_bodies(SphereStore& s) {
  for (std::size_t i = 0; i < 24; ++i) s.body[i] = static_cast<std::int32_t>(i / 8);
}

using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;
template <class Source>
PairSet rows_of(const Source& src) {
  PairSet p;
  for (std::uint32_t i = 0; i < src.rows(); ++i) {
    for (const std::uint32_t j : src.row(i)) p.insert({i, j});
    for (const std::uint32_t j : src.far_row(i)) p.insert({i, j});
  }
  return p;
}

std::uint64_t fnv(std::uint64_t h, const void* data, std::size_t bytes) {
  const auto* c = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < bytes; ++k) h = (h ^ c[k]) * 0x100000001b3ULL;
  return h;
}
std::uint64_t state_hash(const SphereStore& s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  h = fnv(h, s.pos.data(), s.pos.size() * sizeof(Vec3));
  h = fnv(h, s.vel.data(), s.vel.size() * sizeof(Vec3));
  h = fnv(h, s.omega.data(), s.omega.size() * sizeof(Vec3));
  return h;
}

}  // namespace

// Derivation: a pair (i, j) with body[i] == body[j] >= 0 must be absent from
// every row of both sources, and every other pair the bodiless source lists
// must still be there: the rows with bodies are exactly the rows without
// minus the intra-body pairs.
TEST(WeldEngine, IntraBodyPairsNeverEnterThePairRows) {
  SphereStore free = moving_aggregate(120, 3);
  SphereStore welded = free;
  label_bodies(welded);
  const double r = reference_radius(free);
  for (const bool far_split : {false, true}) {
    VerletList a(3.0 * r, 0.5 * r, far_split ? 0.5 * r : no_cutoff), b(3.0 * r, 0.5 * r, far_split ? 0.5 * r : no_cutoff);
    a.build(free);
    b.build(welded);
    PairSet expected;
    std::size_t intra = 0;
    for (const auto& [i, j] : rows_of(a)) {
      if (welded.body[i] >= 0 && welded.body[i] == welded.body[j]) ++intra;
      else expected.insert({i, j});
    }
    EXPECT_GT(intra, 20u) << "the test bodies should hold listed pairs";
    EXPECT_EQ(rows_of(b), expected) << "Verlet list, far split " << far_split;
  }
  AllPairs all_free, all_welded;
  all_free.update(free);
  all_welded.update(welded);
  EXPECT_FALSE(all_free.explicit_rows());
  EXPECT_TRUE(all_welded.explicit_rows());
  PairSet expected;
  for (const auto& [i, j] : rows_of(all_free))
    if (!(welded.body[i] >= 0 && welded.body[i] == welded.body[j])) expected.insert({i, j});
  EXPECT_EQ(rows_of(all_welded), expected);
  // the diagnostics visit the same pairs
  PairSet visited;
  all_welded.for_each_pair(welded, [&](std::uint32_t i, std::uint32_t j) { visited.insert({i, j}); });
  EXPECT_EQ(visited, expected);
}

// Derivation: both sources visit the same pairs with bodies (the Verlet list
// excludes intra-body pairs at its build, AllPairs by explicit rows) and the
// cutoff is applied in the force loop, so with the same cutoff the forces
// agree bit for bit, as they do without bodies (tests/engine/test_pair_search).
TEST(WeldEngine, VerletListEqualsExplicitAllPairsWithBodies) {
  SphereStore a = moving_aggregate(200, 4);
  label_bodies(a);
  SphereStore b = a;
  const ContactParams p;
  const double rc = 4.0 * reference_radius(a);
  VerletList list(rc, 0.5e-5);
  list.build(a);
  AllPairs all;
  all.update(b);
  compute_pair_forces(a, p, rc, list);
  compute_pair_forces(b, p, rc, all);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.force[i], b.force[i]) << "sphere " << i;
    ASSERT_EQ(a.torque[i], b.torque[i]) << "sphere " << i;
  }
}

// Golden hashes of the full state (pos, vel, omega bytes) after 300 steps of
// a 100-sphere aggregate, cutoff and exact paths, produced by the free-sphere
// engine (first recorded before rigid bodies were added to it, commit
// 9cc3ae3; regenerated for the reordered contact summation of the force
// loop, 2026-12-16; same compiler flags: -ffp-contract=off makes them
// independent of -march). Without bodies the engine must still produce
// exactly these bytes, with no BodyStore and with an empty one. Regenerate
// only for an intended change of the free path.
TEST(WeldEngine, WithoutBodiesTheEngineIsBitIdenticalToBefore) {
  const std::uint64_t golden[2] = {0x71067fd502b85379ULL, 0x6072c8f15b27e567ULL};
  for (const bool exact : {false, true}) {
    EngineConfig cfg;  // the defaults of commit 9cc3ae3, pinned so that a change of defaults does not move the golden
    cfg.c = 0.01;
    cfg.cutoff_gap = 9.0;
    cfg.skin = 0.5;
    cfg.far_gap = 3.0;
    cfg.far_refresh = 1e-3;
    cfg.exact_pairs = exact;
    SphereStore s1 = moving_aggregate(100, 5);
    SphereStore s2 = s1;
    Engine e1(s1, resolve(cfg, s1, 6.1));
    e1.run(300);
    rigid::BodyStore none;
    Engine e2(s2, resolve(cfg, s2, 6.1), &none);
    e2.run(300);
    EXPECT_EQ(state_hash(s1), state_hash(s2)) << "exact " << exact;
    EXPECT_EQ(state_hash(s1), golden[exact]) << "exact " << exact << ": 0x" << std::hex << state_hash(s1);
    EXPECT_EQ(e1.contact_signature(), e2.contact_signature());
  }
}

// Derivation: members move rigidly with v_i = V + w x r_i, w_i = w, so the
// per-sphere sums of the diagnostics, 1/2 sum m v^2 + 1/2 sum I_i w^2, equal
// the body's 1/2 M V^2 + 1/2 w.I_b w (I_b includes the 0.4 m r^2 terms) up
// to roundoff; the same for momentum. Checked after steps with forces, where
// members' velocities must have been refreshed after the second half-kick.
// And: the members' mutual distances stay fixed to roundoff while the free
// spheres around them move.
TEST(WeldEngine, DiagnosticsCountBodiesThroughTheirMembers) {
  for (const bool exact : {false, true}) {
    SphereStore s = moving_aggregate(80, 6);
    label_bodies(s);
    rigid::BodyStore b = rebuild_bodies(s);
    ASSERT_EQ(b.size(), 3u);
    const std::vector<Vec3> x0 = s.pos;
    EngineConfig cfg;
    cfg.exact_pairs = exact;
    Engine e(s, resolve(cfg, s, 6.1), &b);
    EXPECT_TRUE(e.has_bodies());
    e.run(2000);
    const Diagnostics d = e.diagnostics();
    double ke_free = 0.0;
    Vec3 p_free{};
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.body[i] < 0) {
        ke_free += 0.5 * s.mass[i] * norm2(s.vel[i]) + 0.5 * s.inertia[i] * norm2(s.omega[i]);
        p_free += s.mass[i] * s.vel[i];
      }
    const double ke_bodies = rigid::kinetic_energy(b);
    EXPECT_GT(ke_bodies, 0.0);
    EXPECT_NEAR(d.kinetic(), ke_free + ke_bodies, 1e-12 * d.kinetic());
    double p_scale = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) p_scale += s.mass[i] * norm(s.vel[i]);
    EXPECT_LT(norm(d.momentum - (p_free + rigid::momentum(b))), 1e-13 * p_scale);
    // rigid members, moved free spheres
    double moved = 0.0, worst = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      moved = std::max(moved, norm(s.pos[i] - x0[i]));
      for (std::size_t j = i + 1; j < s.size(); ++j)
        if (s.body[i] >= 0 && s.body[i] == s.body[j]) {
          const double d0 = norm(x0[j] - x0[i]);
          worst = std::max(worst, std::abs(norm(s.pos[j] - s.pos[i]) - d0) / d0);
        }
    }
    EXPECT_GT(moved, 1e-9) << "nothing moved";
    EXPECT_LT(worst, 1e-12) << "a body deformed";
  }
}
