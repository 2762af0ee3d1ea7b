#pragma once
// Is the aggregate one connected piece? Contact graph: i ~ j when
// d < factor (ri + rj) (SPEC: factor 1.01). Union-find over all pairs.
#include "state/sphere_store.hpp"

namespace dustagg {

std::size_t connected_components(const SphereStore& s, double factor = 1.01);
inline bool is_connected(const SphereStore& s, double factor = 1.01) { return connected_components(s, factor) <= 1; }

}  // namespace dustagg
