#include "experiments/test_aggregates.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>
#include <vector>

#include "core/rng.hpp"
#include "growth/ballistic_sticking.hpp"

namespace dustagg {
namespace {
constexpr double shrink = 1.0 - 1e-6;

void shrink_about_centre(SphereStore& s) {
  const Vec3 c = s.centre_of_mass();
  for (auto& x : s.pos) x = c + (x - c) * shrink;
  s.pos_prev = s.pos;
}
}  // namespace

SphereStore compact_fcc_aggregate(std::size_t n, double radius, double density) {
  // fcc: integer points (i, j, k) with i + j + k even, nearest-neighbour distance sqrt(2) in lattice units
  const double a = 2.0 * radius / std::sqrt(2.0);
  const int half = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n)))) + 2;
  std::vector<std::tuple<long, int, int, int>> sites;
  for (int i = -half; i <= half; ++i)
    for (int j = -half; j <= half; ++j)
      for (int k = -half; k <= half; ++k)
        if (((i + j + k) % 2 + 2) % 2 == 0) sites.emplace_back(static_cast<long>(i * i + j * j + k * k), i, j, k);
  std::sort(sites.begin(), sites.end());
  SphereStore s;
  s.reserve(n);
  for (std::size_t q = 0; q < n && q < sites.size(); ++q) {
    const auto [d2, i, j, k] = sites[q];
    s.add({a * i, a * j, a * k}, radius, density);
  }
  shrink_about_centre(s);
  return s;
}

SphereStore porous_ballistic_aggregate(std::size_t n, const MonomerRadii& radii, double density, std::uint64_t seed) {
  Rng rng({seed, 0x626b6763ULL});  // "bpca"
  std::vector<Vec3> pos{{0, 0, 0}};
  std::vector<double> rad{radii.draw(rng)};
  while (pos.size() < n) {
    const double r = radii.draw(rng);
    const StickResult hit = stick_projectile(pos, rad, {Vec3{}}, {r}, rng);
    pos.push_back(hit.positions[0]);
    rad.push_back(r);
  }
  SphereStore s;
  s.reserve(n);
  for (std::size_t i = 0; i < n; ++i) s.add(pos[i], rad[i], density);
  shrink_about_centre(s);
  return s;
}

}  // namespace dustagg
