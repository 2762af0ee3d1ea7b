#include "metrics/coordination.hpp"

#include <algorithm>

#include "metrics/cell_grid.hpp"

namespace dustagg::metrics {

std::size_t count_contacts(std::span<const Vec3> x, std::span<const double> r, double relative_tolerance) {
  if (x.size() < 2) return 0;
  const double r_max = *std::max_element(r.begin(), r.end());
  const double cell = 2.0 * r_max * (1.0 + relative_tolerance) * (1.0 + 1e-12);
  std::vector<CellGrid<3>::Point> p(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) p[i] = {x[i].x, x[i].y, x[i].z};
  CellGrid<3> grid(p, cell);
  std::size_t count = 0;
  grid.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) {
    const double reach = (r[i] + r[j]) * (1.0 + relative_tolerance);
    if (norm2(x[i] - x[j]) <= reach * reach) ++count;
  });
  return count;
}

double mean_coordination(std::span<const Vec3> x, std::span<const double> r, double relative_tolerance) {
  if (x.empty()) return 0.0;
  return 2.0 * static_cast<double>(count_contacts(x, r, relative_tolerance)) / static_cast<double>(x.size());
}

}  // namespace dustagg::metrics
