#pragma once
// Mean coordination number (SPEC section 7): 2 x (number of pairs in
// contact) / N, where spheres i and j are in contact when
//   |x_i - x_j| <= (r_i + r_j) (1 + kContactTolerance).
// The relative tolerance 1e-9 lets spheres that touch exactly in exact
// arithmetic (d = r_i + r_j up to round-off in the file's decimal positions,
// ~1e-15 relative for positions printed with 17 digits, ~1e-10 for ~10 digits)
// count as touching, while gaps of a nanometre on a micron grain do not.
// Pair search: cell list (cell side 2 r_max (1 + tol)), O(N log N).
// The same pass finds pairs that overlap so far that the centre of one lies
// inside the other (|x_i - x_j| < max(r_i, r_j)): no contact of a grown
// aggregate comes near that (its overlaps are a small fraction of a radius),
// but a row written twice or spheres placed on top of each other do, and
// every metric counts each sphere whole (SPEC section 7), so the volume,
// a_eff and the porosities of such a set are off (P_abc may be < 0).
#include <cstddef>
#include <span>

#include "core/vec3.hpp"

namespace dustagg::metrics {

inline constexpr double kContactTolerance = 1e-9;

struct ContactCensus {
  std::size_t contacts = 0;  // unordered pairs in contact
  std::size_t engulfing = 0;  // of them, pairs with one centre inside the other sphere
  std::size_t first_i = 0, first_j = 0;  // the engulfing pair with the smallest (i, j), i < j (if any)
};

ContactCensus contact_census(std::span<const Vec3> x, std::span<const double> r,
                             double relative_tolerance = kContactTolerance);

// Number of unordered pairs in contact.
std::size_t count_contacts(std::span<const Vec3> x, std::span<const double> r,
                           double relative_tolerance = kContactTolerance);

// 2 * count_contacts / N (0 for N = 1).
double mean_coordination(std::span<const Vec3> x, std::span<const double> r,
                         double relative_tolerance = kContactTolerance);

// The same from a count already made: 2 contacts / n (0 for n = 0).
inline double mean_coordination(std::size_t contacts, std::size_t n) {
  return n == 0 ? 0.0 : 2.0 * static_cast<double>(contacts) / static_cast<double>(n);
}

}  // namespace dustagg::metrics
