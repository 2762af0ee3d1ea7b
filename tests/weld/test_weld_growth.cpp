// Welded fragments in growth (growth/collision.hpp, growth/welding.hpp; SPEC
// sections 4-5): fragments arrive as one rigid body each, stay rigid through
// every later collision, stick, conserve momentum, and behave like their
// bound copies at low speed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>

#include <nlohmann/json.hpp>

#include "core/constants.hpp"
#include "growth/connectivity.hpp"
#include "growth/growth_test_support.hpp"
#include "growth/grow.hpp"
#include "growth/rigid_motion.hpp"
#include "growth/welding.hpp"
#include "io/aggregate_file.hpp"
#include "support/run_command.hpp"

namespace dustagg {
namespace {

using growth_test::make_library;
using growth_test::stores_identical;
using growth_test::TempDir;

// Two aggregates of 5 monomers grown by collisions at 1000 K (every stage kept).
const FragmentLibrary& library() {
  static const FragmentLibrary lib = make_library(2, 5, 1000, GrowthMode::collisions);
  return lib;
}

GrowthPlan weld_plan(std::uint32_t n, std::uint32_t m, std::uint64_t seed, GrowthMode mode = GrowthMode::collisions) {
  GrowthPlan p = make_plan(n, m, std::nullopt);
  p.seed = seed;
  p.mode = mode;
  p.library = &library();
  p.weld = true;
  return p;
}

// Distance of sphere 0 (the monomer) from the centre of mass of the others (the fragment).
double monomer_to_fragment(const SphereStore& s) {
  Vec3 c{};
  double m = 0.0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    c += s.mass[i] * s.pos[i];
    m += s.mass[i];
  }
  return norm(s.pos[0] - c / m);
}

// Largest relative change of a mutual distance between the spheres [first,
// first + count) of `s` and the same spheres of projectile `p`.
double worst_distance_change(const SphereStore& s, std::size_t first, const Projectile& p) {
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double d0 = norm(p.pos[j] - p.pos[i]);
      worst = std::max(worst, std::abs(norm(s.pos[first + j] - s.pos[first + i]) - d0) / d0);
    }
  return worst;
}

// Derivation: with weld, each fragment of M = 5 is one body with ids 0, 1, 2
// in arrival order (the initial target is body 0, each projectile the next
// unused id); a welded fragment at 1000 K (thermal speed ~2.7 cm/s, far below
// sticking speeds) sticks, so the result is one connected piece of 15. A
// body's members only ever move rigidly: the mutual distances of fragment p
// at the end (after 2 or 1 later collisions, each with its own BodyStore
// rebuilt from the ids) equal those of the drawn fragment to roundoff
// (1e-12 relative; one rebuild and one step each change them by ~1e-16).
// Against this, the spheres of a BOUND fragment move relative to each other
// (contact springs), so the test would fail if welding did nothing.
TEST(WeldGrowth, WeldedFragmentsStickStayRigidAndKeepTheirBodyIds) {
  const GrowthPlan plan = weld_plan(15, 5, 8);
  const GrowthState st = grow(plan, EngineConfig{}, CollisionSettings{});
  ASSERT_EQ(st.aggregate.size(), 15u);
  EXPECT_EQ(connected_components(st.aggregate, 1.01), 1u);
  for (std::size_t i = 0; i < 15; ++i) EXPECT_EQ(st.aggregate.body[i], static_cast<std::int32_t>(i / 5)) << i;
  for (const auto& r : st.records) EXPECT_GT(r.contacts, 0u);
  for (std::uint32_t p = 0; p < plan.C; ++p)
    EXPECT_LT(worst_distance_change(st.aggregate, 5 * p, draw_projectile(plan, p)), 1e-12) << "fragment " << p;

  GrowthPlan bound = plan;
  bound.weld = false;
  const GrowthState sb = grow(bound, EngineConfig{}, CollisionSettings{});
  for (std::size_t i = 0; i < 15; ++i) EXPECT_EQ(sb.aggregate.body[i], -1);
  EXPECT_GT(worst_distance_change(sb.aggregate, 0, draw_projectile(plan, 0)), 1e-9)
      << "a bound fragment should deform measurably (else this test cannot tell welded from bound)";
}

// Derivation: collide() adds velocities in the pair's zero-momentum frame
// (m_t v_t + m_p v_p = 0), BodyStore::add gives each body exactly its
// members' momentum, all pair forces are equal and opposite (F_ij = -F_ji,
// and the body kick applies sum F_i), and re-centring moves positions only.
// So the final total momentum equals the target's plus the projectile's
// carried momenta, to roundoff: 1e-12 of sum m |v| (the scale of the sums).
TEST(WeldGrowth, MomentumIsConservedInACollisionWithAWeldedProjectile) {
  const Projectile first = library().aggregates[0].stages[4];
  const Projectile proj = library().aggregates[1].stages[4];
  SphereStore target;
  for (std::size_t k = 0; k < first.size(); ++k)
    target.add(first.pos[k], first.radius[k], 2.25, first.vel[k], first.omega[k], 0);
  Vec3 p0 = target.momentum();
  for (std::size_t k = 0; k < proj.size(); ++k) p0 += sphere_mass(proj.radius[k], 2.25) * proj.vel[k];
  const CollisionRecord rec = collide(target, proj, EngineConfig{}, CollisionSettings{}, 11, 1, {}, true);
  ASSERT_EQ(target.size(), 10u);
  EXPECT_GT(rec.contacts, 0u);
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(target.body[i], static_cast<std::int32_t>(i / 5));
  double scale = 0.0;
  for (std::size_t i = 0; i < target.size(); ++i) scale += target.mass[i] * norm(target.vel[i]);
  ASSERT_GT(scale, 0.0);
  EXPECT_LT(norm(target.momentum() - p0), 1e-12 * scale) << "dP = " << norm(target.momentum() - p0)
                                                           << ", scale " << scale;
}

// A welded and a bound copy of the same fragment (stage 5, at rest), fired
// with the same seed (same speed, direction and start) head-on at one
// monomer at rest (R_t = 0: the aim passes through the monomer's centre), at
// a temperature giving a mean speed of 1 cm/s.
//
// Derivation of "close": at 1 cm/s the collision energy is ~4e-15 erg, ~1e-4
// of the vdW binding of one contact, so the bound fragment's springs are
// barely loaded (elastic displacement <~ 1e-4 r) and none of its contacts
// can roll or break; the welded copy differs from it only by those elastic
// displacements and by the internal vibration the bound copy carries. Both
// monomers should therefore end at the same place on the fragment. Compared
// after removing the best rigid motion (the whole spins, and the two runs may
// settle at different times): every sphere within 5e-3 r0 of its place in
// the other run (non_rigid_displacement, Kabsch; 50 times the elastic
// estimate, measured 2.3e-4 r0), and the monomer's distance from the
// fragment's centre of mass the same to 5e-3 r0 (measured 4e-5 r0). A
// monomer that stuck on another sphere of the fragment, or rolled on it,
// would be off by ~r0.
TEST(WeldGrowth, WeldedAndBoundCopiesEndCloseAtLowSpeed) {
  Projectile frag = library().aggregates[0].stages[4];
  for (auto& v : frag.vel) v = {};
  for (auto& w : frag.omega) w = {};
  const double r0 = 1e-5;
  const double m_p = frag.mass(2.25);
  CollisionSettings cs;
  cs.temperature = std::numbers::pi * m_p * 1.0 * 1.0 / (8.0 * constants::k_boltzmann);  // mean speed 1 cm/s
  SphereStore results[2];
  CollisionRecord recs[2];
  for (const bool weld : {false, true}) {
    SphereStore& t = results[weld];
    t.add({}, r0, 2.25);
    recs[weld] = collide(t, frag, EngineConfig{}, cs, 21, 1, {}, weld);
    ASSERT_EQ(t.size(), 6u);
    EXPECT_EQ(connected_components(t, 1.01), 1u) << "weld " << weld;
  }
  EXPECT_EQ(recs[0].speed, recs[1].speed);
  EXPECT_GT(recs[0].speed, 0.1);
  EXPECT_LT(recs[0].speed, 3.0);
  EXPECT_EQ(recs[0].retries, 0u);
  EXPECT_EQ(recs[1].retries, 0u);
  const double shape = non_rigid_displacement(results[0].pos, results[1].pos);
  const double place = std::abs(monomer_to_fragment(results[0]) - monomer_to_fragment(results[1]));
  RecordProperty("shape_rmsd_max_over_r0", std::to_string(shape / r0));
  std::printf("welded vs bound: speed %.3g cm/s, max non-rigid displacement %.3g r0, monomer place %.3g r0, "
              "steps bound %llu welded %llu\n",
              recs[0].speed, shape / r0, place / r0, static_cast<unsigned long long>(recs[0].steps),
              static_cast<unsigned long long>(recs[1].steps));
  EXPECT_LT(shape, 5e-3 * r0);
  EXPECT_LT(place, 5e-3 * r0);
}

// A sensitive collision: a BOUND fragment of 5 at rest (stage 5 of a library
// aggregate grown with c = 0.03 and the energy criterion alone, near_gap = 0:
// a fixed initial condition; other fragments happen not to be sensitive) hit
// by a monomer at ~1.5 cm/s (seed 21), as in the test above. Under the
// paper's kinetic sliding law c = 0.0025 ... 0.015 all give the same result,
// which is also the welded copy's, while c = 0.0175, 0.02, 0.03 and 0.04 make
// the fragment restructure (its spheres end 0.81-1.49 r0 from that result;
// 0.06 happens not to; results/validation/README.md, study c): the kinetic
// law chatters about v_t = 0 by a step of order mu_s F_el dt / m, and this
// collision amplifies that. The spring law (a static branch) gives the welded copy's result at
// every c from 0.005 to 0.06 (measured 1.9e-4 to 2.1e-4 r0 from it).
SphereStore sensitive_collision(SlidingLaw law, double c, bool weld) {
  static const Projectile frag = [] {
    EngineConfig lib_engine;
    lib_engine.c = 0.03;
    CollisionSettings lib_coll;
    lib_coll.near_gap = 0.0;
    const FragmentLibrary lib = make_library(1, 5, 1000, GrowthMode::collisions, lib_engine, lib_coll);
    Projectile p = lib.aggregates[0].stages[4];
    for (auto& v : p.vel) v = {};
    for (auto& w : p.omega) w = {};
    return p;
  }();
  CollisionSettings cs;
  cs.temperature = std::numbers::pi * frag.mass(2.25) / (8.0 * constants::k_boltzmann);  // mean speed 1 cm/s
  EngineConfig e;
  e.c = c;
  e.contact.sliding_law = law;
  SphereStore t;
  t.add({}, 1e-5, 2.25);
  collide(t, frag, e, cs, 21, 1, {}, weld);
  EXPECT_EQ(t.size(), 6u);
  return t;
}

// The default time-step factor is converged for the sensitive collision:
// halving c leaves its outcome unchanged to 5e-3 r0 (same measures as
// above). So a default raised to 0.03 fails here (measured: 1.49 r0 against
// c/2). Collisions of bound fragments are often this sensitive to any small
// change (timestep_study: c/2 against c changes ~7% of them by more than 0.1
// r0), so whether a larger c is acceptable is an ensemble question
// (results/validation/README.md); this test makes sure a change of the
// default does not go unnoticed.
TEST(WeldGrowth, LowSpeedBoundCollisionIsConvergedInTheTimeStepAtTheDefault) {
  const double r0 = 1e-5, c = EngineConfig{}.c;
  const SphereStore at_c = sensitive_collision(SlidingLaw::kinetic, c, false);
  const SphereStore at_half = sensitive_collision(SlidingLaw::kinetic, 0.5 * c, false);
  const double shape = non_rigid_displacement(at_c.pos, at_half.pos);
  const double place = std::abs(monomer_to_fragment(at_c) - monomer_to_fragment(at_half));
  std::printf("c = %g vs c/2: max non-rigid displacement %.3g r0, monomer place %.3g r0\n", c, shape / r0,
              place / r0);
  EXPECT_LT(shape, 5e-3 * r0);
  EXPECT_LT(place, 5e-3 * r0);
}

// The case is sensitive (so the test above can fail): under the kinetic law
// c = 0.03 restructures the fragment, ending it >= 0.5 r0 from the welded
// copy's result; and the spring law does not: at c = 0.01, 0.03 and 0.06 the
// bound fragment ends within 5e-3 r0 of its welded copy (measured 2e-4 r0),
// so for this collision the spring law's outcome does not depend on c.
TEST(WeldGrowth, SensitiveBoundCollisionDependsOnCUnderTheKineticLawOnly) {
  const double r0 = 1e-5;
  const auto bound_vs_welded = [&](SlidingLaw law, double c, const SphereStore& welded) {
    const double shape = non_rigid_displacement(sensitive_collision(law, c, false).pos, welded.pos);
    std::printf("%s law, c = %g: bound vs welded %.3g r0\n", law == SlidingLaw::kinetic ? "kinetic" : "spring", c,
                shape / r0);
    return shape;
  };
  const SphereStore kinetic_welded = sensitive_collision(SlidingLaw::kinetic, 0.01, true);
  EXPECT_GT(bound_vs_welded(SlidingLaw::kinetic, 0.03, kinetic_welded), 0.5 * r0)
      << "the case is no longer sensitive: the test above cannot fail";
  const SphereStore spring_welded = sensitive_collision(SlidingLaw::spring, 0.01, true);
  for (const double c : {0.01, 0.03, 0.06})
    EXPECT_LT(bound_vs_welded(SlidingLaw::spring, c, spring_welded), 5e-3 * r0) << "spring law, c = " << c;
}

// Derivation: sequential sticking has no dynamics, so welding only labels
// each fragment (ids 0, 1 in order); monomers (M = 1) are never welded.
TEST(WeldGrowth, StickingLabelsFragmentsAndLeavesMonomersFree) {
  const GrowthState st = grow(weld_plan(10, 5, 3, GrowthMode::sticking), EngineConfig{}, CollisionSettings{});
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(st.aggregate.body[i], static_cast<std::int32_t>(i / 5));
  GrowthPlan mono = make_plan(6, 1, std::nullopt);
  mono.weld = true;
  mono.mode = GrowthMode::sticking;
  const GrowthState sm = grow(mono, EngineConfig{}, CollisionSettings{});
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(sm.aggregate.body[i], -1);
}

// Derivation: bodies are rebuilt from the body ids at every collision and
// nothing else about them is kept, and aggregate files round-trip bit for
// bit (17 digits), so a welded run resumed from the file written after
// collision 1 equals the uninterrupted run exactly.
TEST(WeldGrowth, ResumeFromAFileIsExactWithWeldedBodies) {
  const GrowthPlan plan = weld_plan(15, 5, 4);
  TempDir dir("weld_resume");
  const std::string path = dir.file("after2.txt");
  GrowthCallbacks cb;
  std::vector<CollisionRecord> records;
  cb.on_stage = [&](const GrowthState& st) {
    if (st.projectiles_used == 2) {
      io::write_aggregate(path, st.aggregate, nlohmann::ordered_json::object());
      records = st.records;
    }
  };
  const GrowthState full = grow(plan, EngineConfig{}, CollisionSettings{}, cb);
  GrowthState partial;
  partial.aggregate = io::read_aggregate_state(path, 2.25);
  partial.records = records;
  partial.projectiles_used = 2;
  const GrowthState resumed = grow(plan, EngineConfig{}, CollisionSettings{}, {}, partial);
  EXPECT_TRUE(stores_identical(full.aggregate, resumed.aggregate));
  EXPECT_TRUE(growth_test::records_identical(full.records, resumed.records));
}

// `dustagg grow --N 20 --M 5 --library LIB --set growth.weld=true` as a user
// runs it. Derivation: C = 4 welded fragments of 5 -> the body column holds
// exactly 4 distinct ids (0..3), 5 consecutive spheres each, the aggregate is
// connected, and the metadata records weld = true.
TEST(WeldGrowth, CliGrowsWeldedFragments) {
  TempDir dir("weld_cli");
  const std::string lib = dir.file("lib"), out = dir.file("agg.txt");
  auto r = testing::run_dustagg("library " + lib + " --count 2 --size 5 --seed 5 --quiet");
  ASSERT_EQ(r.rc, 0) << r.out;
  r = testing::run_dustagg("grow --quiet --N 20 --M 5 --seed 2 --library " + lib +
                           " --set growth.weld=true --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  const SphereStore s = io::read_aggregate_state(out, 2.25);
  ASSERT_EQ(s.size(), 20u);
  std::map<std::int32_t, std::vector<std::size_t>> bodies;
  for (std::size_t i = 0; i < s.size(); ++i) bodies[s.body[i]].push_back(i);
  ASSERT_EQ(bodies.size(), 4u);
  std::int32_t id = 0;
  for (const auto& [b, members] : bodies) {
    EXPECT_EQ(b, id);
    ASSERT_EQ(members.size(), 5u);
    for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(members[k], static_cast<std::size_t>(5 * id) + k);
    ++id;
  }
  EXPECT_EQ(connected_components(s, 1.01), 1u);
  std::ifstream meta(out + ".json");
  const nlohmann::json j = nlohmann::json::parse(meta);
  EXPECT_NE(j.dump().find("\"weld\":true"), std::string::npos) << "weld not recorded in the metadata";
}

}  // namespace
}  // namespace dustagg
