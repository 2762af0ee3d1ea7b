#pragma once
// One growth step by a fully simulated collision (SPEC section 5).
//
// The projectile gets a Maxwell-Boltzmann speed for its mass at temperature T,
// an isotropic direction and an offset uniform within +-R_t in both
// perpendicular directions; aims whose straight path misses are redrawn
// (counted). It is placed on its line where its smallest surface gap to the
// target is g0 (ballistic_sticking.hpp). The
// relative velocity is added, in the zero-momentum frame of the pair, to the
// velocities both already carry. The run then goes on until the system has
// settled -- no contact made or broken, and internal kinetic energy (kinetic
// energy of the sphere centres minus that of the centre-of-mass motion and of
// the rigid rotation of the whole, rigid_motion.hpp) below settle_energy times
// the energy to dissipate, 1/2 mu v^2 + the binding energy of one contact
// |U_vdw(h_min)| of two spheres of radius r_ref = <r^3>^(1/3), all
// the time over a window settle_window, and then no near-contact closing
// (near_gap, settle_criterion.hpp) -- or until max_time (the paper's fixed
// 5e-4 s); in fixed mode it always runs max_time. If the result is not one
// connected piece the pre-collision state is restored and aim and speed are
// redrawn, up to max_retries times. Finally the centre of mass is moved to the
// origin (positions only).
//
// Welded fragments (weld = true, SPEC section 4): a projectile of more than
// one sphere arrives as one rigid body, its spheres labelled with a new body
// id (next_body_id(target), welding.hpp); a single monomer stays free. At
// the start of every attempt the rigid bodies are rebuilt from the sphere
// state alone (rebuild_bodies: one body per distinct SphereStore::body id >= 0,
// members in index order, each taking its members' momentum and angular
// momentum), so that the target's earlier welded projectiles stay rigid too;
// the engine moves them (integrator/engine.hpp), and the members' final
// positions, velocities and spins are left in the SphereStore with their body
// ids unchanged. Nothing else about bodies is kept between collisions, so a
// checkpoint (positions, velocities, spins, body ids) resumes exactly.
// The settle criterion is unchanged: a rigid body's members move rigidly,
// which adds nothing to the internal kinetic energy of the centres unless the
// bodies move relative to each other.
//
// Random numbers: the attempt-th try of collision k draws from the stream
// (seed, k, attempt), so any collision can be replayed alone.
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

#include "growth/projectile.hpp"
#include "growth/settle_criterion.hpp"
#include "integrator/engine_config.hpp"
#include "state/sphere_store.hpp"

namespace dustagg {

struct CollisionSettings {
  double temperature = 1000.0;     // [K]
  bool fixed_duration = false;     // always run max_time (reference for the settle criterion)
  double max_time = 5e-4;          // [s] hard cap, the paper's fixed duration
  double settle_window = 2e-6;     // [s]
  double settle_energy = 1e-6;     // internal KE threshold, fraction of 1/2 mu v^2 + |U_vdw(h_min; r_ref, r_ref)| [-]
  double near_gap = 0.01;          // near-contact check band, fraction of ri + rj (settle_criterion.hpp); 0: off [-]
  std::uint64_t check_every = 200; // steps between settle checks
  double initial_gap = -1.0;       // g0 [cm]; < 0: the smallest monomer radius present
  int max_retries = 10;
  double connect_factor = 1.01;    // contact graph: d < factor (ri + rj)
};

void validate(const CollisionSettings& c);

struct CollisionRecord {
  std::uint32_t index = 0;        // collision number k (1 = the first collision)
  double speed = 0.0;             // relative speed [cm/s]
  double offset = 0.0;            // |offset| of the aim [cm]
  double target_radius = 0.0;     // R_t [cm]
  double simulated_time = 0.0;    // [s], of the successful attempt
  std::uint64_t steps = 0;        // all attempts
  std::uint32_t retries = 0;      // failed attempts before success
  std::uint32_t misses = 0;       // redrawn aims, all attempts
  std::uint32_t contacts = 0;     // overlapping pairs at the end
  bool settled = false;           // stopped by the settle criterion (false: ran to max_time)
  double dt = 0.0;                // [s]

  friend bool operator==(const CollisionRecord&, const CollisionRecord&) = default;
};

// Called at every settle check (settle_criterion.hpp), in fixed mode too.
using CollisionProgress = std::function<void(const CollisionCheck&)>;

// A collision stopped at one of its settle checks (for a batch job's time
// limit, cli/growth_run.hpp), with all it needs to go on: collide() given it
// continues the collision exactly as if it had never stopped -- the same
// steps, the same final state and record, bit for bit. The state is raw
// bytes in this machine's number format (core/byte_stream.hpp).
struct CollisionSnapshot {
  std::uint32_t index = 0;    // collision number k
  std::uint32_t attempt = 0;  // the attempt in progress
  std::uint64_t steps = 0;    // of that attempt so far
  CollisionRecord record;     // as it stood at the start of that attempt (the earlier attempts' misses, steps, retries)
  std::string state;          // the engine's and the settle criterion's state
};

// Asked at every settle check of a collide() call except its first one,
// unless the criterion has just settled: true stops the collision there and
// collide() throws CollisionPaused. (Not asking at the first check makes
// every call go on by at least one check, however often it is stopped.)
using CollisionPause = std::function<bool(const CollisionCheck&)>;

// Asked at the same checks as CollisionPause, when that did not stop the
// collision: `due` true hands `write` the snapshot of the collision there --
// the one CollisionPaused would carry -- and the collision goes on, unchanged
// by it (a growth's timed autosave, so that a kill loses little of a long
// collision; cli/growth_run.hpp).
struct CollisionSave {
  std::function<bool(const CollisionCheck&)> due;
  std::function<void(const CollisionSnapshot&)> write;
};

// Thrown by collide() when `pause` said stop; the target is left as it was before the collision.
struct CollisionPaused : std::runtime_error {
  explicit CollisionPaused(CollisionSnapshot s);
  CollisionSnapshot snapshot;
};

// Appends the projectile to `target` (which ends re-centred) and returns the
// record. Throws RuntimeFailure after max_retries failed attempts.
// `resume`: a snapshot of this collision (index) of this target, projectile
// and settings, to go on from instead of starting it (std::invalid_argument
// if it is of another collision, or its state is not of this one's run).
CollisionRecord collide(SphereStore& target, const Projectile& projectile, const EngineConfig& engine,
                        const CollisionSettings& settings, std::uint64_t seed, std::uint32_t index,
                        const CollisionProgress& progress = {}, bool weld = false, const CollisionPause& pause = {},
                        const CollisionSnapshot* resume = nullptr, const CollisionSave& save = {});

// Places a projectile for sequential sticking: it sticks where it first
// touches, at rest. The record holds index, offset, R_t and misses. With
// weld, a projectile of more than one sphere is labelled as one new body
// (no dynamics, so only the ids change).
CollisionRecord stick(SphereStore& target, const Projectile& projectile, double density, std::uint64_t seed,
                      std::uint32_t index, bool weld = false);

// Target radius R_t: the largest distance from the centre of mass to a sphere centre [cm].
double target_radius(const SphereStore& s);

}  // namespace dustagg
