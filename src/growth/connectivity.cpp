#include "growth/connectivity.hpp"

#include <numeric>
#include <vector>

namespace dustagg {

std::size_t connected_components(const SphereStore& s, double factor) {
  const std::size_t n = s.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::size_t components = n;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double lim = factor * (s.radius[i] + s.radius[j]);
      if (norm2(s.pos[j] - s.pos[i]) < lim * lim) {
        const std::size_t a = find(i), b = find(j);
        if (a != b) {
          parent[a] = b;
          --components;
        }
      }
    }
  return components;
}

}  // namespace dustagg
