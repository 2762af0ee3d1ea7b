#include "rigid/body_store.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace dustagg::rigid {

namespace {
Vec3 divide(const Vec3& a, const Vec3& b) { return {a.x / b.x, a.y / b.y, a.z / b.z}; }
}  // namespace

std::int32_t BodyStore::add(SphereStore& s, std::span<const std::size_t> spheres) {
  if (spheres.empty()) throw std::invalid_argument("rigid body: no spheres");
  if (size() >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw std::invalid_argument("rigid body: too many bodies");
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const std::size_t i = spheres[k];
    if (i >= s.size() || i > std::numeric_limits<std::uint32_t>::max())
      throw std::invalid_argument("rigid body: sphere index " + std::to_string(i) + " out of range");
    if (s.body[i] != -1)
      throw std::invalid_argument("rigid body: sphere " + std::to_string(i) + " already belongs to body " +
                                  std::to_string(s.body[i]));
    for (std::size_t l = 0; l < k; ++l)
      if (spheres[l] == i) throw std::invalid_argument("rigid body: sphere " + std::to_string(i) + " listed twice");
  }
  const std::size_t n = spheres.size();
  std::vector<Vec3> x(n);
  std::vector<double> r(n), m(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = s.pos[spheres[k]];
    r[k] = s.radius[spheres[k]];
    m[k] = s.mass[spheres[k]];
  }
  const BodyTemplate t = make_body_template_from_masses(x, r, m);

  // Rigid motion with the members' momentum and angular momentum.
  Vec3 p{};
  for (std::size_t k = 0; k < n; ++k) p += m[k] * s.vel[spheres[k]];
  const Vec3 v = p / t.mass;
  Vec3 l{};
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = spheres[k];
    l += m[k] * cross(x[k] - t.centre_of_mass, s.vel[i] - v) + s.inertia[i] * s.omega[i];
  }

  const auto j = static_cast<std::int32_t>(size());
  mass.push_back(t.mass);
  moments.push_back(t.moments);
  q.push_back(t.orientation);
  pos.push_back(t.centre_of_mass);
  vel.push_back(v);
  omega_b.push_back(divide(rotate_inverse(t.orientation, l), t.moments));  // I_b^-1 L_b
  force.push_back({});
  torque.push_back({});
  for (std::size_t k = 0; k < n; ++k) {
    member.push_back(static_cast<std::uint32_t>(spheres[k]));
    offset_b.push_back(t.offsets[k]);
    s.body[spheres[k]] = j;
  }
  member_begin.push_back(static_cast<std::uint32_t>(member.size()));

  // Members from the body.
  const Quat& qj = q.back();
  const Vec3 w = rotate(qj, omega_b.back());
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = spheres[k];
    const Vec3 rij = rotate(qj, t.offsets[k]);
    s.pos[i] = t.centre_of_mass + rij;
    s.vel[i] = v + cross(w, rij);
    s.omega[i] = w;
  }
  return j;
}

std::int32_t BodyStore::add_range(SphereStore& s, std::size_t first, std::size_t count) {
  std::vector<std::size_t> idx(count);
  for (std::size_t k = 0; k < count; ++k) idx[k] = first + k;
  return add(s, idx);
}

void BodyStore::set_velocity(std::size_t j, const Vec3& v, const Vec3& omega_inertial) {
  vel[j] = v;
  omega_b[j] = rotate_inverse(q[j], omega_inertial);
}

void BodyStore::clear() { *this = BodyStore{}; }

void update_members(const BodyStore& b, SphereStore& s, History history) {
  for (std::size_t j = 0; j < b.size(); ++j) {
    const Quat qj = b.q[j];
    const Vec3 xj = b.pos[j], vj = b.vel[j];
    const Vec3 w = rotate(qj, b.omega_b[j]);
    for (std::uint32_t k = b.member_begin[j]; k < b.member_begin[j + 1]; ++k) {
      const std::uint32_t i = b.member[k];
      const Vec3 rij = rotate(qj, b.offset_b[k]);
      if (history == History::save) s.pos_prev[i] = s.pos[i];
      s.pos[i] = xj + rij;
      s.vel[i] = vj + cross(w, rij);
      s.omega[i] = w;
    }
  }
}

void update_member_velocities(const BodyStore& b, SphereStore& s) {
  for (std::size_t j = 0; j < b.size(); ++j) {
    const Quat qj = b.q[j];
    const Vec3 vj = b.vel[j];
    const Vec3 w = rotate(qj, b.omega_b[j]);
    for (std::uint32_t k = b.member_begin[j]; k < b.member_begin[j + 1]; ++k) {
      const std::uint32_t i = b.member[k];
      const Vec3 rij = rotate(qj, b.offset_b[k]);
      s.vel[i] = vj + cross(w, rij);
      s.omega[i] = w;
    }
  }
}

namespace {
// Every array of the store, in one order for saving and restoring.
template <class Store, class F>
void each_array(Store& b, F&& f) {
  f(b.mass);
  f(b.moments);
  f(b.q);
  f(b.pos);
  f(b.vel);
  f(b.omega_b);
  f(b.force);
  f(b.torque);
  f(b.member_begin);
  f(b.member);
  f(b.offset_b);
}
}  // namespace

void save_state(ByteWriter& w, const BodyStore& b) {
  each_array(b, [&](const auto& v) { w.put(v); });
}

void restore_state(ByteReader& r, BodyStore& b) {
  each_array(b, [&](auto& v) { r.get(v); });
}

}  // namespace dustagg::rigid
