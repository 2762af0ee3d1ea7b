#pragma once
// Orientation-averaged geometric cross-section (SPEC section 7):
//   <A>   = mean over isotropic directions n of the area of the union of the
//           spheres' projected discs on the plane normal to n        [cm^2]
//   R_gcs = sqrt(<A> / pi),   P_gcs = 1 - (a_eff / R_gcs)^3.
//
// Per direction the union area is exact up to round-off: Green's theorem,
//   area = 1/2 \oint (x dy - y dx),
// taken over the boundary of the union, which is made of the arcs of each
// circle not covered by any other disc. On circle i (centre (X, Y), radius R)
// the arc t1 -> t2 contributes
//   1/2 [R^2 (t2 - t1) + X R (sin t2 - sin t1) - Y R (cos t2 - cos t1)].
// Holes of the union are bounded by uncovered arcs traversed the same way,
// so they are subtracted automatically. Overlapping pairs are found with a
// 2-D cell list; cost O(N k) per direction for k overlaps per disc.
//
// The orientation average uses n_directions quasi-uniform directions with
// equal weights on a Fibonacci (golden-angle) spiral over the whole sphere.
// (Using only a hemisphere, as A(n) = A(-n) would allow, was tried: the seam
// at its equator made the error larger than the full sphere's at equal cost.)
// The only error is this quadrature; the area is not smooth in the direction
// (kinks where two centres line up), so it converges like ~n^(-1.5).
// Measured relative error of <A> at the default 200 directions
// (tests/metrics/test_cross_section.cpp, docs/metrics.md): dimer (exact
// pi + 8/3) 5.9e-5 with its axis on the spiral's pole (as compute_metrics
// puts it) and <= 1.8e-4 (rms 9e-5) over random orientations; a 300-sphere
// BPCA aggregate 5e-5; a 5^3 simple-cubic block 6e-4 (lattice rows line up
// with many directions at once). The error in P_gcs is 1.5 (1 - P_gcs) times
// the relative error of <A>.
#include <span>
#include <vector>

#include "core/vec3.hpp"

namespace dustagg::metrics {

inline constexpr int kDefaultCrossSectionDirections = 200;

struct Disc {
  double x = 0.0, y = 0.0, r = 0.0;
};

// Exact area of the union of discs (r > 0).
double union_area(std::span<const Disc> discs);

// n quasi-uniform unit vectors on the sphere (golden-angle spiral):
// z_k = 1 - (2k + 1)/n, phi_k = k pi (3 - sqrt 5), k = 0..n-1.
std::vector<Vec3> fibonacci_directions(int n);

// Area of the projection of the union of spheres along unit vector `direction`.
double projected_area(std::span<const Vec3> x, std::span<const double> r, const Vec3& direction);

// Mean of projected_area over fibonacci_directions(n_directions).
double mean_projected_area(std::span<const Vec3> x, std::span<const double> r, int n_directions);

}  // namespace dustagg::metrics
