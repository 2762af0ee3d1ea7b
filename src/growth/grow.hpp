#pragma once
// Growth of one aggregate from C projectiles of M monomers (N = C M), SPEC
// sections 5-6: the first projectile is the initial target, C - 1 collisions
// (or sequential stickings) follow. Projectiles are new monomers (M = 1) or
// fragments drawn from a library. Everything random is keyed by (seed,
// collision), so a run resumed from the state after collision k equals the
// uninterrupted run.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "growth/collision.hpp"
#include "growth/fragment_library.hpp"
#include "integrator/engine_config.hpp"
#include "state/monomer_radii.hpp"
#include "state/sphere_store.hpp"

namespace dustagg {

enum class GrowthMode { collisions, sticking };

struct GrowthPlan {
  std::uint32_t N = 30;  // monomers in the final aggregate
  std::uint32_t M = 1;   // monomers per projectile
  std::uint32_t C = 30;  // projectiles
  GrowthMode mode = GrowthMode::collisions;
  std::uint64_t seed = 1;
  MonomerRadii radii;
  const FragmentLibrary* library = nullptr;  // required when M > 1
  // Fragments (M > 1) welded into one rigid body each on arrival, the initial
  // target included (collision.hpp); monomers (M = 1) are free spheres either way.
  bool weld = false;
};

// Resolves N, M, C (exactly one may be missing) and checks N = C M; throws
// ConfigError naming the key otherwise.
GrowthPlan make_plan(std::optional<std::int64_t> n, std::optional<std::int64_t> m, std::optional<std::int64_t> c);

struct GrowthState {
  SphereStore aggregate;
  std::vector<CollisionRecord> records;  // one per collision done
  std::uint32_t projectiles_used = 0;    // 1 after the initial target
};

struct GrowthCallbacks {
  // After each projectile has joined (and at the start, for the initial target).
  std::function<void(const GrowthState&)> on_stage;
  CollisionProgress on_progress;
  // Asked at the settle checks of each collision (collision.hpp): true stops
  // the growth there with CollisionPaused, whose snapshot continues it.
  CollisionPause pause;
  // A snapshot of the collision in progress, taken now and then without stopping it (collision.hpp).
  CollisionSave save;
};

// The projectile number p (0 = initial target) of a plan.
Projectile draw_projectile(const GrowthPlan& plan, std::uint32_t p);

// Grows from scratch, or continues `resume` (a state produced by this plan)
// and, if given, the collision in progress from that state (`collision_in_progress`,
// of the collision that comes next: CollisionPaused's snapshot).
GrowthState grow(const GrowthPlan& plan, const EngineConfig& engine, const CollisionSettings& collision,
                 const GrowthCallbacks& callbacks = {}, std::optional<GrowthState> resume = std::nullopt,
                 const CollisionSnapshot* collision_in_progress = nullptr);

const char* to_string(GrowthMode m);

}  // namespace dustagg
