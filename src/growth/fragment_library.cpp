#include "growth/fragment_library.hpp"

#include <algorithm>
#include <limits>

#include "core/error.hpp"
#include "growth/aim.hpp"

namespace dustagg {

std::size_t FragmentLibrary::max_stage() const {
  if (aggregates.empty()) return 0;
  std::size_t m = std::numeric_limits<std::size_t>::max();
  for (const auto& a : aggregates) m = std::min(m, a.stages.size());
  return m;
}

Projectile FragmentLibrary::draw(std::size_t m, Rng& rng) const {
  if (aggregates.empty()) throw ConfigError("growth.library", "\"" + source + "\"", "the library holds no aggregates");
  if (m < 1 || m > max_stage())
    throw ConfigError("growth.M", std::to_string(m),
                      "must be between 1 and the library's size " + std::to_string(max_stage()) + " (" + source + ")");
  const auto k = static_cast<std::size_t>(rng.uniform() * static_cast<double>(aggregates.size()));
  Projectile p = aggregates[std::min(k, aggregates.size() - 1)].stages[m - 1];
  p.recentre();
  return rotated(p, random_rotation(rng));
}

}  // namespace dustagg
