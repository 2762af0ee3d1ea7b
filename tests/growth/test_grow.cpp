// Growth of whole aggregates (growth/grow.hpp, SPEC sections 5-6).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "growth/connectivity.hpp"
#include "growth/grow.hpp"
#include "growth_test_support.hpp"
#include "io/aggregate_file.hpp"
#include "physics/van_der_waals.hpp"

namespace dustagg {
namespace {

using growth_test::make_library;
using growth_test::min_distance_ratio;
using growth_test::records_identical;
using growth_test::stores_identical;

GrowthPlan monomer_plan(std::uint32_t n, std::uint64_t seed) {
  GrowthPlan p = make_plan(n, 1, std::nullopt);
  p.seed = seed;
  return p;
}

// Checks the invariants of any aggregate grown by collisions.
void expect_grown(const GrowthState& st, const GrowthPlan& plan) {
  ASSERT_EQ(st.aggregate.size(), plan.N);
  EXPECT_EQ(st.projectiles_used, plan.C);
  EXPECT_EQ(st.records.size(), plan.C - 1);
  EXPECT_EQ(connected_components(st.aggregate, 1.01), 1u);
  // no deep interpenetration: d > 0.9 (ri + rj) for every pair
  EXPECT_GT(min_distance_ratio(st.aggregate), 0.9);
  EXPECT_LT(norm(st.aggregate.centre_of_mass()), 1e-12 * 1e-5) << "not re-centred";
  for (std::size_t k = 0; k < st.records.size(); ++k) {
    const CollisionRecord& r = st.records[k];
    EXPECT_EQ(r.index, k + 1);
    EXPECT_GT(r.speed, 0.0);
    EXPECT_GT(r.steps, 0u);
    EXPECT_GT(r.contacts, 0u);
    EXPECT_LE(r.simulated_time, 5e-4 + 2 * r.dt);
    EXPECT_LE(r.offset, std::sqrt(2.0) * r.target_radius * (1 + 1e-12));
  }
  for (std::size_t i = 0; i < st.aggregate.size(); ++i) {
    EXPECT_EQ(st.aggregate.body[i], -1);
    EXPECT_GT(st.aggregate.radius[i], 0.0);
  }
}

// Derivation: the reference time-step rule (SPEC 3) with the stiffness rule
// (SPEC 2), where k_in sets k_eff: dt = c sqrt(m_min / k_in) with
// k_in = kappa (4 pi rho / 3) r_max v_eff^2 / dmax^2 and m_min = (4 pi rho / 3)
// r_min^3, i.e. dt v_eff = (c dmax / sqrt(kappa)) r_min^(3/2) / r_max^(1/2),
// r_min and r_max over the spheres in motion (0..k for collision k, monomers
// in order of arrival), v_eff = max(v, v_floor). Returns how many collisions
// brought a new smallest or largest monomer, so that a caller can require the
// check to discriminate (a rule fed the target alone would fail there).
int expect_time_steps_follow_the_smallest_and_largest_monomer(const GrowthState& st, const EngineConfig& e) {
  const SphereStore& a = st.aggregate;
  const double scale = e.c * e.stiffness.dmax / std::sqrt(e.stiffness.kappa);
  int new_extremes = 0;
  double r_min = a.radius[0], r_max = a.radius[0];
  for (const CollisionRecord& rec : st.records) {
    const double r = a.radius[rec.index];
    if (r < r_min || r > r_max) ++new_extremes;
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
    // the k_in branch of k_eff holds (else the closed form below does not apply)
    const double v_eff = std::max(rec.speed, e.stiffness.v_floor);
    const double k_in = e.stiffness.kappa * (4.0 * constants::pi * e.density / 3.0) * r_max * v_eff * v_eff /
                        (e.stiffness.dmax * e.stiffness.dmax);
    EXPECT_GT(k_in * e.stiffness.dmax * r_min, vdw::force(e.contact.h_min, r_max, r_min, e.contact.hamaker));
    const double expected = scale * std::pow(r_min, 1.5) / std::sqrt(r_max) / v_eff;
    EXPECT_NEAR(rec.dt / expected, 1.0, 1e-12) << "collision " << rec.index;
  }
  return new_extremes;
}

// Derivation: 9 thermal monomer collisions at 1000 K, each far below the
// sticking speed, must all stick (retries allowed) into one connected piece of
// exactly 10 monomers with contacts only slightly overlapping.
TEST(Grow, TenMonomersGiveOneConnectedAggregate) {
  const GrowthPlan plan = monomer_plan(10, 3);
  int stages = 0;
  std::size_t last_size = 0;
  GrowthCallbacks cb;
  cb.on_stage = [&](const GrowthState& st) {
    ++stages;
    EXPECT_EQ(st.aggregate.size(), last_size + 1) << "one monomer per stage";
    EXPECT_EQ(st.projectiles_used, static_cast<std::uint32_t>(stages));
    EXPECT_EQ(connected_components(st.aggregate), 1u) << "stage " << stages;
    last_size = st.aggregate.size();
  };
  const GrowthState st = grow(plan, EngineConfig{}, CollisionSettings{}, cb);
  EXPECT_EQ(stages, 10);
  expect_grown(st, plan);
  int settled = 0;
  for (const auto& r : st.records) settled += r.settled;
  EXPECT_GE(settled, 8) << "the settle criterion rarely fires";
  // lognormal radii (the default) differ
  EXPECT_NE(st.aggregate.radius[0], st.aggregate.radius[1]);
  // each collision's time step follows its smallest and largest monomer so far
  EXPECT_GE(expect_time_steps_follow_the_smallest_and_largest_monomer(st, EngineConfig{}), 2);
}

// Derivation: C = 4 fragments of M = 5 from a monomer-grown library (stage-5
// snapshots) -> 20 monomers in one piece; every collision adds exactly M.
TEST(Grow, TwentyByFragmentsOfFiveGiveOneConnectedAggregate) {
  const FragmentLibrary lib = make_library(2, 5, 1000, GrowthMode::collisions);
  ASSERT_EQ(lib.max_stage(), 5u);
  for (const auto& a : lib.aggregates)
    for (std::size_t m = 0; m < a.stages.size(); ++m) ASSERT_EQ(a.stages[m].size(), m + 1);

  GrowthPlan plan = make_plan(20, 5, std::nullopt);
  ASSERT_EQ(plan.C, 4u);
  plan.seed = 8;
  plan.library = &lib;
  std::vector<std::size_t> sizes;
  std::optional<SphereStore> first;  // the grown aggregate at stage 1: the initial target
  GrowthCallbacks cb;
  cb.on_stage = [&](const GrowthState& st) {
    sizes.push_back(st.aggregate.size());
    if (!first) first = st.aggregate;
  };
  const GrowthState st = grow(plan, EngineConfig{}, CollisionSettings{}, cb);
  EXPECT_EQ(sizes, (std::vector<std::size_t>{5, 10, 15, 20}));
  expect_grown(st, plan);

  // the fragments keep their internal geometry: the initial target's spheres
  // are some library stage-5 snapshot rotated, so their mutual distances at
  // stage 1 of the growth equal those of a library aggregate (up to rounding)
  ASSERT_TRUE(first.has_value());
  ASSERT_EQ(first->size(), 5u);
  bool matches_some = false;
  for (const auto& a : lib.aggregates) {
    const Projectile& s = a.stages[4];
    bool same = true;
    for (std::size_t i = 0; i < 5; ++i) {
      same = same && s.radius[i] == first->radius[i];
      for (std::size_t j = i + 1; j < 5; ++j)
        same = same && std::abs(norm(s.pos[i] - s.pos[j]) - norm(first->pos[i] - first->pos[j])) < 1e-12 * 1e-5;
    }
    matches_some = matches_some || same;
  }
  EXPECT_TRUE(matches_some) << "the initial target is not a rigidly rotated library snapshot";
}

// A fragment draw is a rotated copy: distances and radii are kept, the centre
// of mass is at the origin, and velocities/spins are carried over (rotated).
TEST(Grow, FragmentDrawIsARotatedSnapshotWithItsVelocities) {
  FragmentLibrary lib;
  lib.source = "<test>";
  LibraryAggregate a;
  Projectile s1;
  s1.pos = {{0, 0, 0}};
  s1.vel = {{1, 2, 3}};
  s1.omega = {{4, 5, 6}};
  s1.radius = {1e-5};
  Projectile s2 = s1;
  s2.pos.push_back({2e-5, 0, 0});
  s2.vel.push_back({-1, 0, 0});
  s2.omega.push_back({0, 0, 7});
  s2.radius.push_back(1e-5);
  a.stages = {s1, s2};
  lib.aggregates.push_back(a);
  Rng rng({3});
  const Projectile p = lib.draw(2, rng);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(norm(p.pos[0] - p.pos[1]), 2e-5, 1e-18);
  EXPECT_LT(norm(p.pos[0] + p.pos[1]), 1e-18) << "not centred on the centre of mass";
  EXPECT_NEAR(norm(p.vel[0]), std::sqrt(14.0), 1e-12);
  EXPECT_NEAR(norm(p.omega[1]), 7.0, 1e-12);
  // the same rotation acts on positions, velocities and spins: every dot
  // product with the separation d (stage (2e-5, 0, 0)) and between the
  // vectors is kept, and so is the handedness of a triple product
  const Vec3 d = p.pos[1] - p.pos[0];
  EXPECT_NEAR(dot(p.vel[0], d), 2e-5, 1e-17);
  EXPECT_NEAR(dot(p.vel[1], d), -2e-5, 1e-17);
  EXPECT_NEAR(dot(p.omega[0], d), 8e-5, 1e-17);
  EXPECT_NEAR(dot(p.omega[1], d), 0.0, 1e-17);
  EXPECT_NEAR(dot(p.vel[0], p.omega[0]), 32.0, 1e-12);
  EXPECT_NEAR(dot(p.vel[0], p.omega[1]), 21.0, 1e-12);
  EXPECT_NEAR(dot(cross(p.vel[0], p.omega[0]), d), -6e-5, 1e-17);
  EXPECT_THROW(lib.draw(3, rng), ConfigError);
}

// The full growth of plan, and its state after k projectiles (none if it never had k).
struct FullAndStage {
  GrowthState full;
  std::optional<GrowthState> stage;
};
FullAndStage grow_keeping_stage(const GrowthPlan& plan, const EngineConfig& ec, std::uint32_t k) {
  FullAndStage r;
  GrowthCallbacks cb;
  cb.on_stage = [&](const GrowthState& st) {
    if (st.projectiles_used == k) r.stage = st;
  };
  r.full = grow(plan, ec, CollisionSettings{}, cb);
  return r;
}

// A stage written to a file and read back, as the CLI checkpoint does
// (positions, velocities, spins only; records and projectile count as they were).
GrowthState through_file(const GrowthState& stage, double density, const growth_test::TempDir& dir) {
  const std::string path = dir.file("stage.txt");
  io::write_aggregate(path, stage.aggregate, nlohmann::ordered_json::object());
  GrowthState from_file;
  from_file.aggregate = io::read_aggregate_state(path, density);
  from_file.records = stage.records;
  from_file.projectiles_used = stage.projectiles_used;
  return from_file;
}

// Derivation: every random number of projectile p and of collision k is drawn
// from streams keyed by (seed, p) and (seed, k, attempt), and the engine is
// rebuilt from the state at the start of every collision, so continuing the
// stage-k state must give the uninterrupted result bit for bit -- from the
// in-memory snapshot and from the state written to and read back from a file.
TEST(Grow, ResumeFromAStageEqualsTheUninterruptedRun) {
  const GrowthPlan plan = monomer_plan(8, 21);
  const std::uint32_t k = 4;
  const FullAndStage r = grow_keeping_stage(plan, EngineConfig{}, k);
  const GrowthState& full = r.full;
  ASSERT_TRUE(r.stage);
  ASSERT_EQ(r.stage->aggregate.size(), k);

  const GrowthState resumed = grow(plan, EngineConfig{}, CollisionSettings{}, {}, r.stage);
  EXPECT_TRUE(stores_identical(full.aggregate, resumed.aggregate));
  EXPECT_TRUE(records_identical(full.records, resumed.records));
  EXPECT_EQ(resumed.projectiles_used, plan.C);

  // through a file, as the CLI checkpoint does
  growth_test::TempDir dir("resume");
  const GrowthState from_file = through_file(*r.stage, EngineConfig{}.density, dir);
  ASSERT_TRUE(stores_identical(from_file.aggregate, r.stage->aggregate));
  const GrowthState resumed2 = grow(plan, EngineConfig{}, CollisionSettings{}, {}, from_file);
  EXPECT_TRUE(stores_identical(full.aggregate, resumed2.aggregate));
  EXPECT_TRUE(records_identical(full.records, resumed2.records));
}

// The spring sliding law keeps a stretch per contact, but only within a
// collision (a new engine starts with none), so a checkpoint between
// collisions, which holds no stretch, resumes bit for bit too. Fails if the
// stretch is ever carried from one collision to the next without being
// checkpointed.
TEST(Grow, ResumeWithTheSpringSlidingLawEqualsTheUninterruptedRun) {
  const GrowthPlan plan = monomer_plan(6, 23);
  EngineConfig ec;
  ec.contact.sliding_law = SlidingLaw::spring;
  const FullAndStage r = grow_keeping_stage(plan, ec, 3);
  const GrowthState& full = r.full;
  ASSERT_TRUE(r.stage);
  growth_test::TempDir dir("resume_spring");
  const GrowthState resumed = grow(plan, ec, CollisionSettings{}, {}, through_file(*r.stage, ec.density, dir));
  EXPECT_TRUE(stores_identical(full.aggregate, resumed.aggregate));
  EXPECT_TRUE(records_identical(full.records, resumed.records));
  // and the law is in effect: the kinetic law grows another aggregate from the same seed
  const GrowthState kinetic = grow(plan, EngineConfig{}, CollisionSettings{});
  EXPECT_FALSE(stores_identical(full.aggregate, kinetic.aggregate));
}

// Same plan and seed: bit-identical state; another seed: another aggregate.
TEST(Grow, SameSeedIsBitIdenticalOtherSeedDiffers) {
  const GrowthState a = grow(monomer_plan(5, 77), EngineConfig{}, CollisionSettings{});
  const GrowthState b = grow(monomer_plan(5, 77), EngineConfig{}, CollisionSettings{});
  EXPECT_TRUE(stores_identical(a.aggregate, b.aggregate));
  EXPECT_TRUE(records_identical(a.records, b.records));
  const GrowthState c = grow(monomer_plan(5, 78), EngineConfig{}, CollisionSettings{});
  EXPECT_FALSE(stores_identical(a.aggregate, c.aggregate));
  EXPECT_NE(a.aggregate.radius, c.aggregate.radius);
  // the plan's N (and hence C) does not change the first projectiles: growth to
  // 5 is a prefix of growth to 6 (streams are keyed by projectile, not by plan size)
  for (std::uint32_t p = 0; p < 5; ++p) {
    const Projectile x = draw_projectile(monomer_plan(5, 77), p), y = draw_projectile(monomer_plan(50, 77), p);
    EXPECT_EQ(x.radius, y.radius);
  }
}

// Sequential sticking (ballistic PCA): no dynamics, every newcomer touches an
// earlier sphere exactly and overlaps none; the result is one piece of N.
TEST(Grow, SequentialStickingThirtyMonomers) {
  GrowthPlan plan = monomer_plan(30, 5);
  plan.mode = GrowthMode::sticking;
  std::size_t stages = 0;
  GrowthCallbacks cb;
  cb.on_stage = [&](const GrowthState& st) {
    ++stages;
    const SphereStore& s = st.aggregate;
    ASSERT_EQ(s.size(), stages);
    if (s.size() < 2) return;
    const std::size_t j = s.size() - 1;  // the newcomer
    double best = 1e300;
    for (std::size_t i = 0; i < j; ++i) {
      const double sum = s.radius[i] + s.radius[j];
      const double gap = (norm(s.pos[j] - s.pos[i]) - sum) / sum;
      EXPECT_GT(gap, -1e-10) << "newcomer overlaps sphere " << i << " at stage " << stages;
      best = std::min(best, std::abs(gap));
    }
    EXPECT_LT(best, 1e-10) << "newcomer at stage " << stages << " touches nothing";
    EXPECT_EQ(s.vel[j], Vec3{}) << "a stuck monomer is at rest";
  };
  const GrowthState st = grow(plan, EngineConfig{}, CollisionSettings{}, cb);
  ASSERT_EQ(st.aggregate.size(), 30u);
  EXPECT_EQ(stages, 30u);
  EXPECT_EQ(connected_components(st.aggregate, 1.01), 1u);
  EXPECT_GT(min_distance_ratio(st.aggregate), 1.0 - 1e-10) << "overlap in a sticking aggregate";
  EXPECT_EQ(st.records.size(), 29u);
  std::uint32_t misses = 0;
  for (const auto& r : st.records) misses += r.misses;
  EXPECT_GT(misses, 0u) << "29 aims at a growing porous target never missed";
  EXPECT_LT(norm(st.aggregate.centre_of_mass()), 1e-12 * 1e-5);
  // deterministic
  const GrowthState again = grow(plan, EngineConfig{}, CollisionSettings{});
  EXPECT_TRUE(stores_identical(st.aggregate, again.aggregate));
}

TEST(Grow, SequentialStickingWithFragments) {
  const FragmentLibrary lib = make_library(3, 6, 50, GrowthMode::sticking);
  GrowthPlan plan = make_plan(24, 6, std::nullopt);
  plan.mode = GrowthMode::sticking;
  plan.library = &lib;
  plan.seed = 2;
  const GrowthState st = grow(plan, EngineConfig{}, CollisionSettings{});
  ASSERT_EQ(st.aggregate.size(), 24u);
  EXPECT_EQ(connected_components(st.aggregate), 1u);
  EXPECT_GT(min_distance_ratio(st.aggregate), 1.0 - 1e-10);
}

TEST(Grow, FragmentsWithoutALibraryOrTooLargeAreConfigErrors) {
  GrowthPlan plan = make_plan(10, 2, std::nullopt);
  plan.mode = GrowthMode::sticking;
  try {
    grow(plan, EngineConfig{}, CollisionSettings{});
    FAIL() << "M > 1 without a library accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "growth.library");
  }
  const FragmentLibrary lib = make_library(1, 3, 1, GrowthMode::sticking);
  plan = make_plan(8, 4, std::nullopt);
  plan.mode = GrowthMode::sticking;
  plan.library = &lib;
  try {
    grow(plan, EngineConfig{}, CollisionSettings{});
    FAIL() << "M = 4 from a library of size 3 accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "growth.M");
    EXPECT_NE(std::string(e.what()).find("3"), std::string::npos) << e.what();
  }
}

TEST(Grow, MakePlanResolvesAndRejects) {
  GrowthPlan p = make_plan(12, 3, std::nullopt);
  EXPECT_EQ(p.C, 4u);
  p = make_plan(std::nullopt, 3, 4);
  EXPECT_EQ(p.N, 12u);
  p = make_plan(12, std::nullopt, 6);
  EXPECT_EQ(p.M, 2u);
  p = make_plan(12, 3, 4);
  EXPECT_EQ(p.N, 12u);
  auto key_of = [](auto f) -> std::string {
    try {
      f();
    } catch (const ConfigError& e) {
      return e.key();
    }
    return "(no error)";
  };
  EXPECT_EQ(key_of([] { make_plan(10, 3, std::nullopt); }), "growth.M");
  EXPECT_EQ(key_of([] { make_plan(10, 2, 3); }), "growth.N");
  EXPECT_EQ(key_of([] { make_plan(10, std::nullopt, 4); }), "growth.C");
  EXPECT_EQ(key_of([] { make_plan(10, std::nullopt, std::nullopt); }), "growth.M");
  EXPECT_EQ(key_of([] { make_plan(0, 1, std::nullopt); }), "growth.N");
  EXPECT_EQ(key_of([] { make_plan(10, -1, std::nullopt); }), "growth.M");
}

}  // namespace
}  // namespace dustagg
