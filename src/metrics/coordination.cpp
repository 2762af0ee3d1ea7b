#include "metrics/coordination.hpp"

#include <algorithm>

#include "metrics/cell_grid.hpp"

namespace dustagg::metrics {

ContactCensus contact_census(std::span<const Vec3> x, std::span<const double> r, double relative_tolerance) {
  ContactCensus c;
  if (x.size() < 2) return c;
  const double r_max = *std::max_element(r.begin(), r.end());
  const double cell = 2.0 * r_max * (1.0 + relative_tolerance) * (1.0 + 1e-12);
  std::vector<CellGrid<3>::Point> p(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) p[i] = {x[i].x, x[i].y, x[i].z};
  CellGrid<3> grid(p, cell);
  grid.for_each_candidate_pair([&](std::uint32_t a, std::uint32_t b) {
    const double reach = (r[a] + r[b]) * (1.0 + relative_tolerance);
    const double d2 = norm2(x[a] - x[b]);
    if (d2 > reach * reach) return;
    ++c.contacts;
    const double inner = std::max(r[a], r[b]);
    if (d2 >= inner * inner) return;
    const std::size_t i = std::min(a, b), j = std::max(a, b);
    if (c.engulfing++ == 0 || i < c.first_i || (i == c.first_i && j < c.first_j)) {
      c.first_i = i;
      c.first_j = j;
    }
  });
  return c;
}

std::size_t count_contacts(std::span<const Vec3> x, std::span<const double> r, double relative_tolerance) {
  return contact_census(x, r, relative_tolerance).contacts;
}

double mean_coordination(std::span<const Vec3> x, std::span<const double> r, double relative_tolerance) {
  return mean_coordination(count_contacts(x, r, relative_tolerance), x.size());
}

}  // namespace dustagg::metrics
