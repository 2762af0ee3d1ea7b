#include "state/sphere_store.hpp"

#include <algorithm>
#include <limits>

#include "core/constants.hpp"

namespace dustagg {

double sphere_mass(double radius, double density) {
  return 4.0 / 3.0 * constants::pi * density * radius * radius * radius;
}

std::size_t SphereStore::add(const Vec3& x, double r, double density, const Vec3& v, const Vec3& w,
                             std::int32_t body_id) {
  const double m = sphere_mass(r, density);
  pos.push_back(x);
  pos_prev.push_back(x);
  vel.push_back(v);
  omega.push_back(w);
  force.push_back({});
  torque.push_back({});
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(0.4 * m * r * r);
  body.push_back(body_id);
  return pos.size() - 1;
}

void SphereStore::clear() { *this = SphereStore{}; }

void SphereStore::reserve(std::size_t n) {
  for (auto* a : {&pos, &pos_prev, &vel, &omega, &force, &torque}) a->reserve(n);
  for (auto* a : {&radius, &mass, &inertia}) a->reserve(n);
  body.reserve(n);
}

double SphereStore::total_mass() const {
  double m = 0.0;
  for (double mi : mass) m += mi;
  return m;
}

Vec3 SphereStore::centre_of_mass() const {
  Vec3 c{};
  for (std::size_t i = 0; i < size(); ++i) c += mass[i] * pos[i];
  return c / total_mass();
}

Vec3 SphereStore::momentum() const {
  Vec3 p{};
  for (std::size_t i = 0; i < size(); ++i) p += mass[i] * vel[i];
  return p;
}

Vec3 SphereStore::angular_momentum(const Vec3& about) const {
  Vec3 l{};
  for (std::size_t i = 0; i < size(); ++i)
    l += mass[i] * cross(pos[i] - about, vel[i]) + inertia[i] * omega[i];
  return l;
}

double SphereStore::min_radius() const {
  return radius.empty() ? 0.0 : *std::min_element(radius.begin(), radius.end());
}
double SphereStore::max_radius() const {
  return radius.empty() ? 0.0 : *std::max_element(radius.begin(), radius.end());
}
double SphereStore::min_mass() const {
  return mass.empty() ? 0.0 : *std::min_element(mass.begin(), mass.end());
}

void SphereStore::translate(const Vec3& shift) {
  for (auto& x : pos) x -= shift;
  for (auto& x : pos_prev) x -= shift;
}

namespace {
// Every array of the store, in one order for saving and restoring.
template <class Store, class F>
void each_array(Store& s, F&& f) {
  f(s.pos);
  f(s.pos_prev);
  f(s.vel);
  f(s.omega);
  f(s.force);
  f(s.torque);
  f(s.radius);
  f(s.mass);
  f(s.inertia);
  f(s.body);
}
}  // namespace

void save_state(ByteWriter& w, const SphereStore& s) {
  each_array(s, [&](const auto& v) { w.put(v); });
}

void restore_state(ByteReader& r, SphereStore& s) {
  each_array(s, [&](auto& v) { r.get(v); });
}

}  // namespace dustagg
