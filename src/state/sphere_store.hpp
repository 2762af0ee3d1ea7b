#pragma once
// Per-sphere state as a structure of arrays. Index i is the same sphere in
// every array. Positions [cm], velocities [cm/s], angular velocities [rad/s],
// radii [cm], masses [g], moments of inertia [g cm^2], forces [dyn],
// torques [dyn cm]. `body` is the owning rigid body (-1: a free sphere).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/byte_stream.hpp"
#include "core/vec3.hpp"

namespace dustagg {

struct SphereStore {
  std::vector<Vec3> pos;       // [cm]
  std::vector<Vec3> pos_prev;  // positions at the previous force evaluation [cm] (history of the hysteretic spring)
  std::vector<Vec3> vel;       // [cm/s]
  std::vector<Vec3> omega;     // [rad/s]
  std::vector<Vec3> force;     // [dyn]
  std::vector<Vec3> torque;    // [dyn cm]
  std::vector<double> radius;  // [cm]
  std::vector<double> mass;    // [g]
  std::vector<double> inertia; // 0.4 m r^2 [g cm^2]
  std::vector<std::int32_t> body;

  std::size_t size() const { return pos.size(); }

  // Appends a solid sphere of the given density [g/cm^3]; returns its index.
  std::size_t add(const Vec3& x, double r, double density, const Vec3& v = {}, const Vec3& w = {},
                  std::int32_t body_id = -1);
  void clear();
  void reserve(std::size_t n);

  double total_mass() const;
  Vec3 centre_of_mass() const;
  Vec3 momentum() const;                        // [g cm/s]
  Vec3 angular_momentum(const Vec3& about) const;  // orbital + spin [g cm^2/s]
  double min_radius() const;
  double max_radius() const;
  double min_mass() const;
  // Shifts all positions (and the spring history) by -c.
  void translate(const Vec3& shift);
};

// Every array, bit for bit (integrator/engine.hpp, Engine::save_state).
void save_state(ByteWriter& w, const SphereStore& s);
void restore_state(ByteReader& r, SphereStore& s);

// Mass of a solid sphere [g].
double sphere_mass(double radius, double density);

}  // namespace dustagg
