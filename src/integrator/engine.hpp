#pragma once
// The time-stepping engine for free spheres: velocity Verlet, kick-drift-kick,
// for v and w (SPEC section 3):
//   v += F/m dt/2, w += tau/I dt/2;  x += v dt;  forces(x);  v += F/m dt/2, w += tau/I dt/2.
// The pair source (exact all-pairs or cutoff Verlet list) is chosen once, at
// construction; the stepping loop is instantiated for that choice so the hot
// loop carries no runtime switch.
// Validity: dt must be a small fraction of the contact period sqrt(m/k) (the
// reference rule gives 1/600 of it with c = 0.01).
//
// Rigid bodies (welded fragments, SPEC section 4): an optional BodyStore whose
// members are spheres of the same SphereStore (SphereStore::body[i] = the
// body). Members are moved by rigid/rigid_integrator.hpp, in its documented
// order, around the same force evaluation:
//   free kick; body half_kick, drift, update_members(save); free drift;
//   pair forces (intra-body pairs are not in the rows); reduce_forces;
//   free kick; body half_kick; update_member_velocities.
// Member positions, velocities and spins in the SphereStore are therefore
// current after every step (the diagnostics' per-sphere kinetic energy, momentum and
// angular momentum then equal the bodies' own, since I_b includes each
// sphere's 0.4 m r^2). Whether bodies are present is decided once per run():
// with none, the free-sphere loop is the same code as without a BodyStore.
#include <cstdint>
#include <functional>
#include <limits>
#include <variant>

#include "core/byte_stream.hpp"
#include "diagnostics/energy.hpp"
#include "interaction/pair_forces.hpp"
#include "neighbour/all_pairs.hpp"
#include "neighbour/verlet_list.hpp"
#include "physics/contact_params.hpp"
#include "rigid/body_store.hpp"
#include "state/sphere_store.hpp"

namespace dustagg {

struct EngineSettings {
  ContactParams contact;
  bool exact_pairs = false;  // true: all pairs, no cutoff (validation reference)
  double gap_cutoff = 0.0;   // surface gap beyond which vdW is neglected [cm] (cutoff path)
  double skin = 0.0;         // Verlet skin [cm] (cutoff path)
  // Far pairs (gap >= near_gap + skin at the list build) get their vdW force
  // recomputed only when some sphere has moved more than far_refresh since
  // the last refresh (and at every list build); near_gap >= gap_cutoff: all
  // pairs every step. (cutoff path)
  double near_gap = std::numeric_limits<double>::infinity();  // [cm]
  double far_refresh = 0.0;                                   // [cm]
  double dt = 0.0;           // [s]
};

void validate(const EngineSettings& e);

class Engine {
 public:
  // bodies (optional, not owned, must outlive the engine): rigid bodies made
  // of spheres of `spheres`, consistent with spheres.body (members' state as
  // BodyStore::add / update_members leave it).
  Engine(SphereStore& spheres, EngineSettings settings, rigid::BodyStore* bodies = nullptr);

  // Advances n steps. If `every` > 0, calls stop(engine) after each `every`
  // steps and returns early when it says true. Returns the steps taken.
  using StopCheck = std::function<bool(const Engine&)>;
  std::uint64_t run(std::uint64_t n, std::uint64_t every = 0, const StopCheck& stop = {});

  // Call after changing positions, velocities or the sphere set from outside
  // (or the bodies: then change them through the BodyStore and call
  // rigid::update_members first).
  void reset_after_edit();

  // The whole state of the run, bit for bit: the spheres (and bodies), time
  // and steps, the pair list, the far pairs' cached forces and the spring
  // law's stretches. restore_state on an engine made with the same settings
  // for the same sphere set (and as many bodies) goes on exactly as this one
  // would have: a collision stopped for a batch job's time limit continues
  // as if it had not stopped (growth/collision.hpp, CollisionSnapshot). It
  // throws std::invalid_argument for a state of another sphere count, body
  // count or time step (and std::runtime_error for truncated bytes).
  void save_state(ByteWriter& w) const;
  void restore_state(ByteReader& r);

  Diagnostics diagnostics() const;
  const SphereStore& spheres() const { return s_; }
  SphereStore& spheres() { return s_; }
  const rigid::BodyStore* bodies() const { return bodies_; }
  bool has_bodies() const { return bodies_ && bodies_->size() > 0; }
  const EngineSettings& settings() const { return cfg_; }
  double time() const { return time_; }
  std::uint64_t steps() const { return steps_; }
  std::uint32_t contacts() const { return last_.contacts; }
  std::uint64_t contact_signature() const { return last_.signature; }
  double effective_cutoff() const { return cfg_.exact_pairs ? no_cutoff : cfg_.gap_cutoff; }
  std::uint64_t list_builds() const;
  std::uint64_t far_refreshes() const { return far_refreshes_; }

 private:
  template <bool Bodies, class Source>
  std::uint64_t run_with(Source& src, std::uint64_t n, std::uint64_t every, const StopCheck& stop);
  void forces();
  template <class Source>
  bool far_due(const Source& src, bool rebuilt);

  SphereStore& s_;
  rigid::BodyStore* bodies_ = nullptr;
  EngineSettings cfg_;
  std::variant<AllPairs, VerletList> source_;
  PairForces pair_forces_;
  std::vector<Vec3> pos_at_far_;  // positions at the last far-force refresh
  std::uint64_t far_refreshes_ = 0;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  PairForceResult last_;
};

}  // namespace dustagg
