// A collision stopped at a settle check and continued from its snapshot
// (growth/collision.hpp, CollisionSnapshot; cli/growth_run.hpp uses it for
// batch jobs' time limits) is the collision that never stopped, bit for bit:
// the same checks, the same final aggregate, the same record -- also when it
// is stopped at every check it allows, in a retried attempt, with the spring
// sliding law (stretches per contact) and with welded fragments (rigid bodies).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "growth/collision.hpp"
#include "growth/grow.hpp"
#include "growth_test_support.hpp"
#include "io/collision_snapshot_file.hpp"

namespace dustagg {
namespace {

using growth_test::make_library;
using growth_test::records_identical;
using growth_test::stores_identical;

// What a check saw, bit for bit.
struct Seen {
  std::uint32_t attempt;
  std::uint64_t steps;
  std::uint64_t signature;
  double internal_energy;
  bool operator==(const Seen& o) const {
    return attempt == o.attempt && steps == o.steps && signature == o.signature &&
           std::memcmp(&internal_energy, &o.internal_energy, sizeof(double)) == 0;
  }
};

struct Outcome {
  SphereStore target;
  std::optional<CollisionRecord> record;  // none: the collision failed
  std::string failure;
  std::vector<Seen> seen;
  int stops = 0;
};

// Runs one collision to its end, stopping it whenever stop_at(check number)
// says so and going on from the snapshot (a fresh call each time, as a resumed job makes).
template <class StopAt>
Outcome collide_stopping(const SphereStore& start, const Projectile& proj, const EngineConfig& engine,
                         const CollisionSettings& settings, std::uint64_t seed, std::uint32_t index, bool weld,
                         StopAt stop_at) {
  Outcome out;
  out.target = start;
  std::optional<CollisionSnapshot> snap;
  std::uint64_t checks = 0;
  const CollisionProgress progress = [&](const CollisionCheck& c) {
    out.seen.push_back({c.attempt, c.steps, c.signature, c.internal_energy});
  };
  const CollisionPause pause = [&](const CollisionCheck&) { return stop_at(checks++); };
  for (;;) {
    try {
      out.record = collide(out.target, proj, engine, settings, seed, index, progress, weld, pause, snap ? &*snap : nullptr);
      return out;
    } catch (const CollisionPaused& p) {
      EXPECT_TRUE(stores_identical(out.target, start)) << "a stopped collision changed the target";
      EXPECT_EQ(p.snapshot.index, index);
      snap = p.snapshot;
      ++out.stops;
    } catch (const RuntimeFailure& f) {
      out.failure = f.what();
      return out;
    }
  }
}

template <class StopAt>
void expect_same_as_unbroken(const SphereStore& start, const Projectile& proj, const EngineConfig& engine,
                             const CollisionSettings& settings, std::uint64_t seed, std::uint32_t index, bool weld,
                             StopAt stop_at, int min_stops) {
  const Outcome unbroken =
      collide_stopping(start, proj, engine, settings, seed, index, weld, [](std::uint64_t) { return false; });
  const Outcome broken = collide_stopping(start, proj, engine, settings, seed, index, weld, stop_at);
  EXPECT_EQ(unbroken.stops, 0);
  EXPECT_GE(broken.stops, min_stops) << "the collision was not stopped often enough to test anything";
  EXPECT_TRUE(broken.seen == unbroken.seen) << "the checks differ (" << broken.seen.size() << " vs "
                                            << unbroken.seen.size() << ")";
  EXPECT_TRUE(stores_identical(broken.target, unbroken.target));
  ASSERT_EQ(broken.record.has_value(), unbroken.record.has_value()) << broken.failure << " / " << unbroken.failure;
  if (unbroken.record) {
    EXPECT_TRUE(records_identical({*broken.record}, {*unbroken.record}));
  }
  EXPECT_EQ(broken.failure, unbroken.failure);
}

// A 6-monomer aggregate grown by collisions, and the plan's next projectile.
struct Next {
  GrowthPlan plan;
  GrowthState state;
  Projectile projectile;
};
Next next_collision(std::uint32_t n, std::uint64_t seed, const EngineConfig& engine) {
  Next x;
  x.plan = make_plan(n + 1, 1, std::nullopt);
  x.plan.seed = seed;
  GrowthPlan to_n = make_plan(n, 1, std::nullopt);
  to_n.seed = seed;
  x.state = grow(to_n, engine, CollisionSettings{});
  x.projectile = draw_projectile(x.plan, n);
  return x;
}

// The default engine with the given sliding law.
EngineConfig config(SlidingLaw law) {
  EngineConfig c;
  c.contact.sliding_law = law;
  return c;
}

class CollisionSnapshotLaw : public ::testing::TestWithParam<SlidingLaw> {};

// Stopped at every check it allows (every second one: each call goes on by one check first).
TEST_P(CollisionSnapshotLaw, StoppedAtEveryCheckItIsTheUnbrokenCollision) {
  const EngineConfig engine = config(GetParam());
  const Next x = next_collision(6, 31, engine);
  expect_same_as_unbroken(x.state.aggregate, x.projectile, engine, CollisionSettings{}, x.plan.seed, 6, false,
                          [](std::uint64_t) { return true; }, 50);
}

INSTANTIATE_TEST_SUITE_P(Laws, CollisionSnapshotLaw, ::testing::Values(SlidingLaw::kinetic, SlidingLaw::spring),
                         [](const auto& info) { return info.param == SlidingLaw::kinetic ? "kinetic" : "spring"; });

// Without cohesion two monomers bounce: every attempt fails, and the
// collision ends in the same clear error, having seen the same checks in each
// attempt, however it was stopped (here every 7th check, in all three attempts).
TEST(CollisionSnapshot, StoppedInRetriedAttemptsItFailsTheSameWay) {
  SphereStore one;
  one.add({}, 1e-5, 2.25, {1, -2, 3}, {4, 5, -6});
  EngineConfig engine;
  engine.contact.cohesion = false;
  CollisionSettings settings;
  settings.fixed_duration = true;
  settings.max_time = 1e-5;
  settings.max_retries = 2;
  MonomerRadii radii;
  radii.kind = MonomerRadii::Kind::constant;
  radii.r0 = 1e-5;
  Rng rng({1});
  const Projectile proj = monomer_projectile(radii, rng);
  const Outcome broken = collide_stopping(one, proj, engine, settings, 5, 1, false,
                                          [](std::uint64_t k) { return k % 7 == 3; });
  EXPECT_NE(broken.failure.find("3 attempts"), std::string::npos) << broken.failure;
  bool stopped_late = false;  // stops in the last attempt too
  for (const Seen& s : broken.seen) stopped_late = stopped_late || s.attempt == 2;
  EXPECT_TRUE(stopped_late);
  expect_same_as_unbroken(one, proj, engine, settings, 5, 1, false, [](std::uint64_t k) { return k % 7 == 3; }, 6);
}

// A whole growth stopped now and then inside its collisions and resumed from
// the stage before with the snapshot, as `dustagg grow --resume` does after a
// time limit: the same aggregate and records as the growth that never stopped.
void expect_growth_survives_stops(const GrowthPlan& plan, int min_stops) {
  const GrowthState unbroken = grow(plan, EngineConfig{}, CollisionSettings{});
  GrowthState stage;
  std::optional<GrowthState> resume;
  std::optional<CollisionSnapshot> snap;
  std::uint64_t checks = 0;
  int stops = 0;
  GrowthCallbacks cb;
  cb.on_stage = [&](const GrowthState& st) { stage = st; };
  cb.pause = [&](const CollisionCheck&) { return ++checks % 97 == 0; };
  for (;;) {
    try {
      const GrowthState done = grow(plan, EngineConfig{}, CollisionSettings{}, cb, resume, snap ? &*snap : nullptr);
      EXPECT_TRUE(stores_identical(done.aggregate, unbroken.aggregate));
      EXPECT_TRUE(records_identical(done.records, unbroken.records));
      break;
    } catch (const CollisionPaused& p) {
      ASSERT_EQ(p.snapshot.index, stage.projectiles_used) << "the snapshot is not of the collision after the stage";
      resume = stage;
      snap = p.snapshot;
      ++stops;
    }
  }
  EXPECT_GE(stops, min_stops);
}

TEST(CollisionSnapshot, AGrowthByMonomersStoppedInsideItsCollisionsIsTheUnbrokenGrowth) {
  GrowthPlan plan = make_plan(8, 1, std::nullopt);
  plan.seed = 12;
  expect_growth_survives_stops(plan, 10);
}

TEST(CollisionSnapshot, AGrowthByWeldedFragmentsStoppedInsideItsCollisionsIsTheUnbrokenGrowth) {
  const FragmentLibrary lib = make_library(2, 4, 1000, GrowthMode::collisions);
  GrowthPlan plan = make_plan(12, 4, std::nullopt);
  plan.seed = 3;
  plan.library = &lib;
  plan.weld = true;
  expect_growth_survives_stops(plan, 5);
}

// An autosave (CollisionSave) at every check leaves the collision as it was,
// each saved snapshot is the one a stop at that check keeps, byte for byte,
// and going on from any of them (a run killed after that save) ends as the
// unbroken collision -- with the kinetic law and the spring law's stretches.
TEST_P(CollisionSnapshotLaw, SavedWithoutStoppingItIsTheUnbrokenCollisionAndEverySaveGoesOn) {
  const EngineConfig engine = config(GetParam());
  const Next x = next_collision(6, 31, engine);
  const CollisionSettings settings;
  const Outcome unbroken = collide_stopping(x.state.aggregate, x.projectile, engine, settings, x.plan.seed, 6, false,
                                            [](std::uint64_t) { return false; });
  ASSERT_TRUE(unbroken.record);

  std::vector<CollisionSnapshot> saved;
  CollisionSave save;
  save.due = [](const CollisionCheck&) { return true; };
  save.write = [&](const CollisionSnapshot& s) { saved.push_back(s); };
  SphereStore target = x.state.aggregate;
  const CollisionRecord rec =
      collide(target, x.projectile, engine, settings, x.plan.seed, 6, {}, false, {}, nullptr, save);
  EXPECT_TRUE(stores_identical(target, unbroken.target)) << "saving changed the collision";
  EXPECT_TRUE(records_identical({rec}, {*unbroken.record}));
  // one save per check but the last (where it settled)
  ASSERT_EQ(saved.size() + 1, unbroken.seen.size());
  ASSERT_GE(saved.size(), 50u) << "too short a collision to test anything";

  for (const std::size_t k : {std::size_t{0}, saved.size() / 2, saved.size() - 1}) {
    // the stop at check k keeps the same bytes
    std::uint64_t checks = 0;
    SphereStore t = x.state.aggregate;
    std::optional<CollisionSnapshot> stopped;
    try {
      collide(t, x.projectile, engine, settings, x.plan.seed, 6, {}, false,
              [&](const CollisionCheck&) { return checks++ + 1 == k; });
    } catch (const CollisionPaused& p) {
      stopped = p.snapshot;
    }
    if (k > 0) {  // (a call's first check cannot stop it)
      ASSERT_TRUE(stopped) << "check " << k;
      EXPECT_EQ(stopped->steps, saved[k].steps);
      EXPECT_TRUE(stopped->state == saved[k].state) << "the save at check " << k << " is not what a stop keeps";
    }
    // and the run killed after save k goes on from it to the same end
    SphereStore going_on = x.state.aggregate;
    const CollisionRecord r =
        collide(going_on, x.projectile, engine, settings, x.plan.seed, 6, {}, false, {}, &saved[k]);
    EXPECT_TRUE(stores_identical(going_on, unbroken.target)) << "from the save at check " << k;
    EXPECT_TRUE(records_identical({r}, {*unbroken.record})) << "from the save at check " << k;
  }
}

// The size of the state stopped at the first check with a contact in the
// first collision of a growth.
std::size_t first_snapshot_size(const GrowthPlan& plan, const EngineConfig& engine) {
  GrowthCallbacks cb;
  cb.pause = [](const CollisionCheck& c) { return c.contacts > 0; };
  try {
    grow(plan, engine, CollisionSettings{}, cb);
  } catch (const CollisionPaused& p) {
    return p.snapshot.state.size();
  }
  ADD_FAILURE() << "the growth was not stopped";
  return 0;
}

// A snapshot's state is raw bytes in this build's layout, and a collision
// file names that layout by io::collision_state_format, so that a file of
// another layout is left alone rather than misread. The state's size for
// three fixed collisions -- monomers under the kinetic law, under the spring
// law (stretches per pair), welded fragments (rigid bodies) -- is pinned
// here per format: a change of what Engine, SettleCriterion or their parts
// save changes a size, and then this test fails until the format is raised
// and the new sizes entered for it.
TEST(CollisionSnapshot, ItsLayoutChangesOnlyWithTheStateFormat) {
  GrowthPlan monomers = make_plan(2, 1, std::nullopt);
  monomers.seed = 5;
  const FragmentLibrary lib = make_library(2, 4, 21, GrowthMode::sticking);
  GrowthPlan welded = make_plan(8, 4, std::nullopt);
  welded.seed = 5;
  welded.library = &lib;
  welded.weld = true;
  const std::vector<std::size_t> sizes = {first_snapshot_size(monomers, config(SlidingLaw::kinetic)),
                                          first_snapshot_size(monomers, config(SlidingLaw::spring)),
                                          first_snapshot_size(welded, config(SlidingLaw::kinetic))};
  // io::collision_state_format -> the three sizes [bytes]
  const std::map<int, std::vector<std::size_t>> pinned = {{1, {783, 815, 3115}}};
  const auto it = pinned.find(io::collision_state_format);
  ASSERT_NE(it, pinned.end()) << "enter the sizes of state format " << io::collision_state_format << " here: "
                              << sizes[0] << ", " << sizes[1] << ", " << sizes[2];
  EXPECT_EQ(sizes, it->second) << "the layout of the collision state changed (sizes now " << sizes[0] << ", "
                               << sizes[1] << ", " << sizes[2]
                               << "): raise io::collision_state_format (io/collision_snapshot_file.hpp) and enter "
                                  "the new sizes for it here";
}

TEST(CollisionSnapshot, ASnapshotOfAnotherCollisionIsRefused) {
  const Next x = next_collision(4, 9, EngineConfig{});
  std::optional<CollisionSnapshot> snap;
  SphereStore target = x.state.aggregate;
  std::uint64_t checks = 0;
  try {
    collide(target, x.projectile, EngineConfig{}, CollisionSettings{}, x.plan.seed, 4, {}, false,
            [&](const CollisionCheck&) { return ++checks == 5; });
  } catch (const CollisionPaused& p) {
    snap = p.snapshot;
  }
  ASSERT_TRUE(snap);
  EXPECT_THROW(collide(target, x.projectile, EngineConfig{}, CollisionSettings{}, x.plan.seed, 5, {}, false, {}, &*snap),
               std::invalid_argument);
  SphereStore smaller = target;
  smaller.pos.pop_back();
  smaller.pos_prev.pop_back();
  smaller.vel.pop_back();
  smaller.omega.pop_back();
  smaller.force.pop_back();
  smaller.torque.pop_back();
  smaller.radius.pop_back();
  smaller.mass.pop_back();
  smaller.inertia.pop_back();
  smaller.body.pop_back();
  EXPECT_THROW(collide(smaller, x.projectile, EngineConfig{}, CollisionSettings{}, x.plan.seed, 4, {}, false, {}, &*snap),
               std::invalid_argument);
}

}  // namespace
}  // namespace dustagg
