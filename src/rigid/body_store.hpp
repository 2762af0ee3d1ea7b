#pragma once
// Rigid bodies (welded fragments) as a structure of arrays, apart from the
// per-sphere SphereStore (SPEC section 4; owner/component split as in Chrono
// DEM-Engine). Index j is the same body in every per-body array.
//
// Per body: mass [g]; principal moments I_b = (I1, I2, I3) [g cm^2] (the
// inertia tensor in the body frame is diag(I_b)); orientation q (body ->
// inertial, unit); centre-of-mass position [cm] and velocity [cm/s]
// (inertial); angular velocity in the BODY frame omega_b [rad/s]; force [dyn]
// and torque about the centre of mass [dyn cm] (inertial) accumulators.
//
// Members (compressed rows): body j owns spheres
//   member[member_begin[j] .. member_begin[j+1])
// with body-frame offsets offset_b[k] (same index k as member) [cm], so that
//   x_i = pos_j + rotate(q_j, offset_b,i).
// A sphere belongs to at most one body; SphereStore::body[i] names it (-1: a
// free sphere, which nothing here touches).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/byte_stream.hpp"
#include "core/quaternion.hpp"
#include "core/vec3.hpp"
#include "rigid/body_template.hpp"
#include "state/sphere_store.hpp"

namespace dustagg::rigid {

struct BodyStore {
  std::vector<double> mass;    // [g]
  std::vector<Vec3> moments;   // principal moments, body frame [g cm^2]
  std::vector<Quat> q;         // body -> inertial
  std::vector<Vec3> pos;       // centre of mass [cm]
  std::vector<Vec3> vel;       // [cm/s]
  std::vector<Vec3> omega_b;   // body frame [rad/s]
  std::vector<Vec3> force;     // inertial [dyn]
  std::vector<Vec3> torque;    // inertial, about the centre of mass [dyn cm]

  std::vector<std::uint32_t> member_begin{0};  // size() + 1 entries
  std::vector<std::uint32_t> member;           // sphere indices
  std::vector<Vec3> offset_b;                  // body-frame offsets, parallel to `member` [cm]

  std::size_t size() const { return mass.size(); }
  std::span<const std::uint32_t> members(std::size_t j) const {
    return {member.data() + member_begin[j], member_begin[j + 1] - member_begin[j]};
  }
  std::span<const Vec3> offsets(std::size_t j) const {
    return {offset_b.data() + member_begin[j], member_begin[j + 1] - member_begin[j]};
  }

  // Welds spheres of `s` into a new body and returns its id (also written to
  // s.body[i]). Geometry from make_body_template_from_masses on the spheres'
  // current positions, radii and masses. Motion: the rigid motion with the
  // spheres' total momentum and angular momentum about the centre of mass
  // (spins included): V = P / M, omega = I^-1 L. Any other motion of the
  // members (their internal kinetic energy) is dropped. The members' pos,
  // vel and omega are then rewritten from the body (positions change by
  // roundoff only); pos_prev, force and torque are left alone.
  // Throws std::invalid_argument for an empty list, an index out of range, or
  // a sphere that already belongs to a body (or is listed twice).
  std::int32_t add(SphereStore& s, std::span<const std::size_t> spheres);
  // The same for the contiguous range [first, first + count).
  std::int32_t add_range(SphereStore& s, std::size_t first, std::size_t count);

  // Sets body j's centre-of-mass velocity [cm/s] and angular velocity given
  // in the INERTIAL frame [rad/s] (stored as omega_b = rotate_inverse(q, w)).
  void set_velocity(std::size_t j, const Vec3& v, const Vec3& omega_inertial);
  Vec3 omega_inertial(std::size_t j) const { return rotate(q[j], omega_b[j]); }

  void clear();
};

// Every array, bit for bit (integrator/engine.hpp, Engine::save_state).
void save_state(ByteWriter& w, const BodyStore& b);
void restore_state(ByteReader& r, BodyStore& b);

// Member spheres from their bodies (SPEC section 4):
//   x_i = x_j + r_ij,  r_ij = rotate(q_j, offset_b,i)
//   v_i = v_j + w_j x r_ij,  w_i = w_j = rotate(q_j, omega_b,j)
// With History::save, pos_prev[i] = pos[i] first (the engine's spring history
// for the drift, as for free spheres); History::keep leaves pos_prev alone.
enum class History { keep, save };
void update_members(const BodyStore& b, SphereStore& s, History history = History::keep);
// Velocities and spins only (after the second half-kick; positions unchanged).
void update_member_velocities(const BodyStore& b, SphereStore& s);

}  // namespace dustagg::rigid
