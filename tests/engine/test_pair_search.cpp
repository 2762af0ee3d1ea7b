// The cutoff Verlet list against the exact all-pairs sum.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/test_aggregates.hpp"
#include "growth/aim.hpp"
#include "integrator/engine.hpp"
#include "integrator/engine_config.hpp"
#include "interaction/pair_forces.hpp"
#include "neighbour/all_pairs.hpp"
#include "neighbour/verlet_list.hpp"

using namespace dustagg;

namespace {
SphereStore aggregate(int kind, std::size_t n) {
  return kind == 0 ? compact_fcc_aggregate(n, 1e-5, 2.25) : porous_ballistic_aggregate(n, MonomerRadii{}, 2.25, 3);
}
}  // namespace

// A pair source that was never built for the spheres would silently offer no
// pairs (zero forces); the force loop refuses it instead.
TEST(PairSearch, ForcesRefuseASourceNotBuiltForTheSpheres) {
  SphereStore a = aggregate(1, 30);
  const ContactParams p;
  EXPECT_THROW(compute_pair_forces(a, p, no_cutoff, AllPairs{}), std::logic_error);
  EXPECT_THROW(compute_pair_forces(a, p, 1e-4, VerletList(1e-4, 1e-6)), std::logic_error);
  AllPairs all;
  all.update(a);
  EXPECT_NO_THROW(compute_pair_forces(a, p, no_cutoff, all));
  SphereStore b = aggregate(1, 31);  // built for 30 spheres, offered 31
  EXPECT_THROW(compute_pair_forces(b, p, no_cutoff, all), std::logic_error);
}

// The list only decides which pairs are visited; the cutoff itself is applied
// in the force loop, so list and all-pairs with the same cutoff agree bit for bit.
TEST(PairSearch, VerletListEqualsAllPairsWithTheSameCutoffExactly) {
  for (int kind : {0, 1}) {
    SphereStore a = aggregate(kind, 400);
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
}

// The documented bound (results/cutoff_study.md): with the default cutoff every
// sphere's net force is within 1e-3 F_vdw(h_min; r0, r0) of the exact sum.
TEST(PairSearch, DefaultCutoffErrorIsBelowTheDocumentedBound) {
  const EngineConfig cfg;
  const ContactParams p;
  const double f0 = vdw::force(p.h_min, 1e-5, 1e-5, p.hamaker);
  for (int kind : {0, 1}) {
    for (std::size_t n : {300, 1000}) {
      SphereStore a = aggregate(kind, n);
      SphereStore b = a;
      const double rc = cfg.cutoff_gap * reference_radius(a);
      VerletList list(rc, cfg.skin * reference_radius(a));
      list.build(a);
      AllPairs all;
      all.update(b);
      compute_pair_forces(a, p, rc, list);
      compute_pair_forces(b, p, no_cutoff, all);
      double worst = 0.0;
      for (std::size_t i = 0; i < a.size(); ++i) {
        worst = std::max(worst, norm(a.force[i] - b.force[i]) / f0);
      }
      EXPECT_LT(worst, 1e-3) << "kind " << kind << " n " << n;
      EXPECT_GT(worst, 0.0) << "the cutoff must matter at all for this test to mean something";
    }
  }
}

// Forces never depend on when the list was rebuilt: two runs with different
// skins (so different rebuild times) are identical bit for bit. (This holds
// with every pair computed every step; the far-force hold makes the near/far
// split, and so forces at the 1e-5 F_vdw level, depend on the build times.)
TEST(PairSearch, TrajectoryDoesNotDependOnTheSkin) {
  SphereStore a = aggregate(1, 60);
  Rng rng({11});
  for (auto& v : a.vel) v = {rng.normal() * 30, rng.normal() * 30, rng.normal() * 30};
  SphereStore b = a;
  EngineConfig cfg;
  cfg.far_gap = cfg.cutoff_gap;
  EngineSettings sa = resolve(cfg, a, 6.1);
  EngineSettings sb = sa;
  sa.skin = 0.05e-5;
  sb.skin = 1.0e-5;
  Engine ea(a, sa), eb(b, sb);
  ea.run(3000);
  eb.run(3000);
  EXPECT_GT(ea.list_builds(), eb.list_builds());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.pos[i], b.pos[i]) << i;
    ASSERT_EQ(a.vel[i], b.vel[i]) << i;
    ASSERT_EQ(a.omega[i], b.omega[i]) << i;
  }
}

// The engine's forces with the default cutoff and far-force hold, after many
// steps of motion, are within the documented bounds of the exact all-pairs
// forces: cutoff error < 1e-3 and hold error < 1e-4 of F_vdw(h_min; r0, r0)
// (results/cutoff_study.md).
TEST(PairSearch, HeldFarForcesStayWithinTheBound) {
  // friction depends on the velocities, which the engine has kicked once more
  // after its last force evaluation: compare without it
  ContactParams p;
  p.sliding = p.rolling = false;
  const double f0 = vdw::force(p.h_min, 1e-5, 1e-5, p.hamaker);
  for (int kind : {0, 1}) {
    SphereStore s = aggregate(kind, 300);
    Rng rng({13});
    for (auto& v : s.vel) v = {rng.normal() * 3, rng.normal() * 3, rng.normal() * 3};
    EngineConfig cfg;
    cfg.contact = p;
    const EngineSettings es = resolve(cfg, s, 6.1);
    Engine e(s, es);
    e.run(3000);
    ASSERT_GT(e.far_refreshes(), 2u);
    const std::vector<Vec3> engine_force = s.force;
    // the same configuration with every pair fresh, same cutoff / exact
    SphereStore fresh = s;
    VerletList all_near(es.gap_cutoff, es.skin);
    all_near.build(fresh);
    compute_pair_forces(fresh, es.contact, es.gap_cutoff, all_near);
    SphereStore exact = s;
    AllPairs all;
    all.update(exact);
    compute_pair_forces(exact, es.contact, no_cutoff, all);
    double hold = 0.0, total = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      hold = std::max(hold, norm(engine_force[i] - fresh.force[i]) / f0);
      total = std::max(total, norm(engine_force[i] - exact.force[i]) / f0);
    }
    EXPECT_LT(hold, 1e-4) << "kind " << kind;
    EXPECT_GT(hold, 0.0) << "kind " << kind << ": the hold must have been used";
    EXPECT_LT(total, 1e-3) << "kind " << kind;
  }
}

// After arbitrary motion within skin/2 the list still holds every pair inside the cutoff.
TEST(PairSearch, ListHoldsEveryPairInsideTheCutoff) {
  SphereStore s = aggregate(1, 500);
  const double rc = 3e-5, skin = 1e-5;
  VerletList list(rc, skin);
  list.build(s);
  Rng rng({5});
  for (auto& x : s.pos) {
    const Vec3 u = random_direction(rng);
    x += u * (0.49 * skin);
  }
  EXPECT_FALSE(list.update(s));  // nobody moved more than skin/2: no rebuild needed
  std::size_t inside = 0, listed_inside = 0;
  for (std::uint32_t i = 0; i < s.size(); ++i)
    for (std::uint32_t j = i + 1; j < s.size(); ++j)
      if (norm(s.pos[j] - s.pos[i]) - s.radius[i] - s.radius[j] < rc) ++inside;
  list.for_each_pair(s, [&](std::uint32_t i, std::uint32_t j) {
    if (norm(s.pos[j] - s.pos[i]) - s.radius[i] - s.radius[j] < rc) ++listed_inside;
  });
  EXPECT_GT(inside, 0u);
  EXPECT_EQ(inside, listed_inside);
}
