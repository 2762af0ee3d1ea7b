#pragma once
// Aiming a projectile at a target (SPEC section 5): an isotropic random
// direction u and an offset uniform in both dimensions of the plane
// perpendicular to u, within +-R_t, R_t the distance from the target's centre
// of mass to its farthest sphere centre.
#include "core/rng.hpp"
#include "core/vec3.hpp"

namespace dustagg {

struct Aim {
  Vec3 direction;  // unit vector, the projectile's direction of travel
  Vec3 offset;     // perpendicular to direction [cm], relative to the target's centre of mass
};

// Uniform on the unit sphere.
Vec3 random_direction(Rng& rng);
// Two unit vectors completing u to a right-handed orthonormal basis.
void perpendicular_basis(const Vec3& u, Vec3& e1, Vec3& e2);
Aim random_aim(Rng& rng, double target_radius);

}  // namespace dustagg

#include "core/quaternion.hpp"

namespace dustagg {
// A uniformly random rotation (Haar measure): a uniform unit quaternion from
// four normal deviates.
Quat random_rotation(Rng& rng);
}  // namespace dustagg
