#pragma once
// A projectile: one or more spheres, positions relative to its centre of mass,
// with the velocities and spins it carries (a library fragment carries those
// of its last growth step; a new monomer is at rest).
#include <cstdint>
#include <vector>

#include "core/quaternion.hpp"
#include "core/rng.hpp"
#include "core/vec3.hpp"
#include "state/monomer_radii.hpp"

namespace dustagg {

struct Projectile {
  std::vector<Vec3> pos;       // relative to the centre of mass [cm]
  std::vector<Vec3> vel;       // [cm/s]
  std::vector<Vec3> omega;     // [rad/s]
  std::vector<double> radius;  // [cm]

  std::size_t size() const { return pos.size(); }
  double mass(double density) const;
  // Moves the origin to the centre of mass (positions only) and returns the old centre.
  Vec3 recentre();
};

struct SphereStore;

Projectile monomer_projectile(const MonomerRadii& radii, Rng& rng);
// A growth stage as a library fragment: the spheres' positions (as they are,
// not re-centred), velocities, spins and radii.
Projectile stage_projectile(const SphereStore& s);
// Rotates positions, velocities and spins by q about the centre of mass.
Projectile rotated(const Projectile& p, const Quat& q);

}  // namespace dustagg
