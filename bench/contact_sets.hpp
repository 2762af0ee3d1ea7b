#pragma once
// Contact sets of a sphere configuration, for comparing end states in the
// growth studies (settle_study, settle_criteria, timestep_study): the pairs
// i < j with d < factor (ri + rj), and how two such sets differ.
#include <cstddef>
#include <set>
#include <utility>
#include <vector>

#include "core/vec3.hpp"

namespace dustagg::bench {

using ContactSet = std::set<std::pair<std::size_t, std::size_t>>;

inline ContactSet contact_set(const std::vector<Vec3>& pos, const std::vector<double>& radius, double factor) {
  ContactSet c;
  for (std::size_t i = 0; i < pos.size(); ++i)
    for (std::size_t j = i + 1; j < pos.size(); ++j) {
      const double lim = factor * (radius[i] + radius[j]);
      if (norm2(pos[j] - pos[i]) < lim * lim) c.insert({i, j});
    }
  return c;
}

struct ContactChange {
  std::size_t made = 0, broken = 0;  // pairs in `after` only, in `before` only
};

inline ContactChange contact_change(const ContactSet& before, const ContactSet& after) {
  ContactChange ch;
  for (const auto& c : after) ch.made += before.count(c) == 0;
  for (const auto& c : before) ch.broken += after.count(c) == 0;
  return ch;
}

}  // namespace dustagg::bench
