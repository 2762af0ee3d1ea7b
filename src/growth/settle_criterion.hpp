#pragma once
// The settle criterion of a collision run (SPEC section 5), apart from the run
// itself so that several criteria can watch one trajectory (bench/settle_criteria).
//
// Every check_every steps the collision run reports a CollisionCheck. The
// system counts as calm at a check when no contact was made or broken since
// the previous check (same contact signature) and the internal kinetic energy
// of the sphere centres (rigid_motion.hpp) is below settle_energy times the
// energy scale of the collision (1/2 mu v^2 + one contact's binding energy,
// collision.hpp). With near_gap = 0 it has settled once it has been calm for
// a window (window_steps) without a break.
//
// With near_gap > 0 it also must not stop while a near-contact is closing:
// after the calm window, the surface gaps of all near pairs (0 < gap <
// near_gap (ri + rj)) are taken, and after one more calm window taken again;
// if any pair's gap, shrinking at the rate measured over that window, would
// close before max_time, the second window starts again from there (a break
// of calm starts everything again). Such slowly closing near-contacts are
// what a criterion on kinetic energy alone misses: they close long after the
// energy is gone and make the coordination number of settle-criterion growth
// too low (results/validation/README.md, study b).
//
// Nothing here changes the trajectory: a criterion that watches a
// fixed-duration run stops (would stop) at exactly the step where a run
// stopped by it ends, since both runs are the same up to that step.
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/byte_stream.hpp"
#include "state/sphere_store.hpp"

namespace dustagg {

struct CollisionCheck {
  std::uint32_t attempt = 0;          // 0 = first try of this collision
  double dt = 0.0;                    // time step of this attempt [s]
  std::uint64_t max_steps = 0;        // steps of this attempt at max_time
  std::uint64_t start_signature = 0;  // contact signature at the start of this attempt
  double time = 0.0;                  // engine time [s]
  std::uint64_t steps = 0;            // steps of this attempt
  std::uint32_t contacts = 0;         // overlapping pairs
  std::uint64_t signature = 0;        // contact-set signature (engine)
  double internal_energy = 0.0;       // internal KE of the centres [erg]
  double energy_scale = 0.0;          // 1/2 mu v^2 + |U_vdw(h_min; r_ref, r_ref)| [erg]
  const SphereStore* spheres = nullptr;
};

struct SettleParams {
  double energy = 1e-6;   // settle_energy [-]
  double window = 2e-6;   // settle_window [s]
  double near_gap = 0.0;  // near-contact band, fraction of ri + rj [-]; 0: no near-contact check
};

class SettleCriterion {
 public:
  // dt, max_steps: of the run; first_signature: its contact signature at the start.
  SettleCriterion(const SettleParams& p, double dt, std::uint64_t max_steps, std::uint64_t first_signature);

  static std::uint64_t window_steps(double settle_window, double dt) {
    return static_cast<std::uint64_t>(std::ceil(settle_window / dt));
  }

  // Internal KE over this criterion's threshold (< 1: calm as to energy).
  double energy_ratio(const CollisionCheck& c) const { return c.internal_energy / (p_.energy * c.energy_scale); }

  // Feeds one check; true once settled (and from then on).
  bool observe(const CollisionCheck& c);

  bool settled() const { return settled_; }
  // Near-contact windows that found a pair still closing (restarts).
  std::uint32_t near_restarts() const { return near_restarts_; }

  // What it has seen so far, bit for bit, for a criterion made with the same
  // parameters to go on from (collision.hpp, CollisionSnapshot).
  void save_state(ByteWriter& w) const;
  void restore_state(ByteReader& r);

 private:
  struct NearPair {
    std::uint32_t i, j;
    double gap;  // [cm]
  };
  void take_near_pairs(const SphereStore& s, std::uint64_t steps);
  bool near_pair_closing(const SphereStore& s, std::uint64_t steps) const;

  SettleParams p_;
  std::uint64_t window_steps_;
  std::uint64_t max_steps_;
  std::uint64_t last_signature_;
  std::uint64_t calm_since_ = 0;
  bool settled_ = false;
  bool near_taken_ = false;
  std::uint64_t near_since_ = 0;
  std::vector<NearPair> near_;
  std::uint32_t near_restarts_ = 0;
};

}  // namespace dustagg
