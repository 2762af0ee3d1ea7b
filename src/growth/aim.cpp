#include "growth/aim.hpp"

#include <cmath>

#include "core/constants.hpp"

namespace dustagg {

Vec3 random_direction(Rng& rng) {
  const double z = rng.uniform(-1.0, 1.0);
  const double phi = 2.0 * constants::pi * rng.uniform();
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {s * std::cos(phi), s * std::sin(phi), z};
}

void perpendicular_basis(const Vec3& u, Vec3& e1, Vec3& e2) {
  const Vec3 helper = std::abs(u.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  e1 = cross(u, helper);
  e1 /= norm(e1);
  e2 = cross(u, e1);
}

Aim random_aim(Rng& rng, double target_radius) {
  Aim a;
  a.direction = random_direction(rng);
  Vec3 e1, e2;
  perpendicular_basis(a.direction, e1, e2);
  a.offset = rng.uniform(-target_radius, target_radius) * e1 + rng.uniform(-target_radius, target_radius) * e2;
  return a;
}

}  // namespace dustagg

namespace dustagg {
Quat random_rotation(Rng& rng) {
  Quat q{rng.normal(), {rng.normal(), rng.normal(), rng.normal()}};
  return normalised(q);
}
}  // namespace dustagg
