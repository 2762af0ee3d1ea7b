#pragma once
// The settle criterion of a collision run (SPEC section 5), apart from the run
// itself so that several criteria can watch one trajectory (bench/settle_criteria).
//
// Every check_every steps the collision run reports a CollisionCheck. The
// system counts as calm at a check when no contact was made or broken since
// the previous check (same contact signature) and the internal kinetic energy
// of the sphere centres (rigid_motion.hpp) is below settle_energy times the
// energy scale of the collision (1/2 mu v^2 + one contact's binding energy,
// collision.hpp). It has settled once it has been calm for window_steps steps
// without a break. Nothing here changes the trajectory: a criterion that
// watches a fixed-duration run stops (would stop) at exactly the step where a
// run stopped by it ends, since both runs are the same up to that step.
#include <cmath>
#include <cstdint>

#include "state/sphere_store.hpp"

namespace dustagg {

struct CollisionCheck {
  std::uint32_t attempt = 0;     // 0 = first try of this collision
  double dt = 0.0;               // time step of this attempt [s]
  std::uint64_t start_signature = 0;  // contact signature at the start of this attempt
  double time = 0.0;             // engine time [s]
  std::uint64_t steps = 0;       // steps of this attempt
  std::uint32_t contacts = 0;    // overlapping pairs
  std::uint64_t signature = 0;   // contact-set signature (engine)
  double internal_energy = 0.0;  // internal KE of the centres [erg]
  double energy_scale = 0.0;     // 1/2 mu v^2 + |U_vdw(h_min; r_ref, r_ref)| [erg]
  const SphereStore* spheres = nullptr;
};

class SettleCriterion {
 public:
  // window_steps = ceil(settle_window / dt); first_signature: the contact
  // signature at the start of the run.
  SettleCriterion(double settle_energy, std::uint64_t window_steps, std::uint64_t first_signature)
      : settle_energy_(settle_energy), window_steps_(window_steps), last_signature_(first_signature) {}

  static std::uint64_t window_steps(double settle_window, double dt) {
    return static_cast<std::uint64_t>(std::ceil(settle_window / dt));
  }

  // Internal KE over this criterion's threshold (< 1: calm as to energy).
  double energy_ratio(const CollisionCheck& c) const { return c.internal_energy / (settle_energy_ * c.energy_scale); }

  // Feeds one check; true once settled (and from then on).
  bool observe(const CollisionCheck& c) {
    if (settled_) return true;
    const bool calm = c.signature == last_signature_ && energy_ratio(c) < 1.0;
    last_signature_ = c.signature;
    if (!calm) calm_since_ = c.steps;
    if (c.steps - calm_since_ >= window_steps_) settled_ = true;
    return settled_;
  }

  bool settled() const { return settled_; }

 private:
  double settle_energy_;
  std::uint64_t window_steps_;
  std::uint64_t last_signature_;
  std::uint64_t calm_since_ = 0;
  bool settled_ = false;
};

}  // namespace dustagg
