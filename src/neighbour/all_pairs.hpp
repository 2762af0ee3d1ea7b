#pragma once
// The exact pair source: every pair i < j, no cutoff. O(N^2); kept as the
// validation reference for the cutoff list and for small systems.
#include <cstdint>

#include "state/sphere_store.hpp"

namespace dustagg {

class AllPairs {
 public:
  bool update(const SphereStore&) { return false; }
  void invalidate() {}
  template <class F>
  void for_each_pair(const SphereStore& s, F&& f) const {
    const auto n = static_cast<std::uint32_t>(s.size());
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j) f(i, j);
  }
  static constexpr bool exact = true;
};

}  // namespace dustagg
