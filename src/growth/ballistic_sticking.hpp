#pragma once
// Sequential sticking (ballistic particle-cluster aggregation, SPEC section 5):
// the projectile travels on a straight line and sticks at first touch; no
// dynamics. The comparison baseline of the predecessor study.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/vec3.hpp"
#include "growth/aim.hpp"

namespace dustagg {

// Distance t >= 0 along unit direction u from point p at which a sphere of
// radius rp centred at p + t u first touches the sphere (x, r); nullopt if never.
std::optional<double> ray_touch(const Vec3& p, const Vec3& u, double rp, const Vec3& x, double r);

// A rigid set of spheres moved along u: returns the smallest distance t at
// which any projectile sphere (pos_p[k] + t u, r_p[k]) touches any target
// sphere, or nullopt on a miss. Projectile starts "far behind": callers place
// it at target_cm + offset - L u with L larger than both extents.
std::optional<double> first_touch(const std::vector<Vec3>& target_pos, const std::vector<double>& target_r,
                                  const std::vector<Vec3>& proj_pos, const std::vector<double>& proj_r,
                                  const Vec3& u);

}  // namespace dustagg

namespace dustagg {

struct StickResult {
  std::vector<Vec3> positions;  // the projectile's sphere centres at first touch [cm]
  std::vector<Vec3> start;      // the same, moved back on the line to a surface gap start_gap [cm]
  Vec3 direction;               // of travel (unit)
  double offset = 0.0;          // |offset| of the aim [cm]
  double target_radius = 0.0;   // R_t [cm]
  std::uint32_t misses = 0;     // aims that missed and were redrawn
};

// Shoots a rigid projectile (sphere centres relative to its own centre of
// mass, radii) at the target along a random aim (aim.hpp) and returns where
// it first touches, and where on the same line its smallest surface gap to
// the target is start_gap (the start of a simulated collision; = positions
// for start_gap 0). Misses (with the true radii) are redrawn, at most
// max_redraws times (then throws RuntimeFailure).
StickResult stick_projectile(const std::vector<Vec3>& target_pos, const std::vector<double>& target_r,
                             const std::vector<Vec3>& proj_rel, const std::vector<double>& proj_r, Rng& rng,
                             double start_gap = 0.0, std::uint32_t max_redraws = 100000);

}  // namespace dustagg
