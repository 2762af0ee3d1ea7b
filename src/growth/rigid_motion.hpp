#pragma once
// The rigid-body part of a set of spheres' motion and what is left over.
//
// Full: centre-of-mass velocity V and the angular velocity of the whole,
// W = I^-1 L (I about the centre of mass, each sphere's own 0.4 m r^2
// included); kinetic_internal() = total KE - 1/2 M V^2 - 1/2 W.L.
//
// Of the centres only: the best rigid fit of the sphere-centre velocities,
// V and W_c minimising sum m |v_i - V - W_c x x_i|^2 (so I_c W_c = L_c with
// point-mass I_c and orbital L_c), and the translational KE left over,
// kinetic_internal_centres. A sphere that spins in place about the axis
// through its contacts (free in the paper model, which has no twisting and
// only weak rolling friction) moves no centre and so adds nothing to it,
// while a rolling or sliding sphere does: this is the part that changes the
// structure, and the one the settle criterion watches.
#include "core/mat3.hpp"
#include "core/vec3.hpp"
#include "state/sphere_store.hpp"

namespace dustagg {

struct RigidMotion {
  Vec3 centre_of_mass;       // [cm]
  Vec3 velocity;             // [cm/s]
  Vec3 angular_velocity;     // [rad/s]
  double kinetic_total = 0;  // [erg]
  double kinetic_rigid = 0;  // [erg], translation + rotation of the whole
  double kinetic_internal() const { return kinetic_total - kinetic_rigid; }
  Vec3 angular_velocity_centres;      // W_c [rad/s]
  double kinetic_internal_centres = 0;  // [erg]
};

RigidMotion rigid_motion(const SphereStore& s);

// Largest displacement of any sphere after removing the best-fit rigid motion
// (Kabsch) between two configurations of the same spheres [cm].
double non_rigid_displacement(const std::vector<Vec3>& a, const std::vector<Vec3>& b);

}  // namespace dustagg
