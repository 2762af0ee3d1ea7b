#include "growth/projectile.hpp"

#include "state/sphere_store.hpp"

namespace dustagg {

double Projectile::mass(double density) const {
  double m = 0.0;
  for (double r : radius) m += sphere_mass(r, density);
  return m;
}

Vec3 Projectile::recentre() {
  Vec3 c{};
  double w = 0.0;
  for (std::size_t i = 0; i < size(); ++i) {
    const double v = radius[i] * radius[i] * radius[i];
    c += v * pos[i];
    w += v;
  }
  c /= w;
  for (auto& x : pos) x -= c;
  return c;
}

Projectile monomer_projectile(const MonomerRadii& radii, Rng& rng) {
  Projectile p;
  p.pos = {Vec3{}};
  p.vel = {Vec3{}};
  p.omega = {Vec3{}};
  p.radius = {radii.draw(rng)};
  return p;
}

Projectile stage_projectile(const SphereStore& s) {
  Projectile p;
  p.pos = s.pos;
  p.vel = s.vel;
  p.omega = s.omega;
  p.radius = s.radius;
  return p;
}

Projectile rotated(const Projectile& p, const Quat& q) {
  Projectile r = p;
  for (std::size_t i = 0; i < p.size(); ++i) {
    r.pos[i] = rotate(q, p.pos[i]);
    r.vel[i] = rotate(q, p.vel[i]);
    r.omega[i] = rotate(q, p.omega[i]);
  }
  return r;
}

}  // namespace dustagg
