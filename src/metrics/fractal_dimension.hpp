#pragma once
// Fractal dimension of an aggregate, two estimators (SPEC section 7).
//
// Box counting over the spheres' volume. A box (cube of side eps) is occupied
// when it intersects a sphere's volume: the distance from the sphere centre
// to the box is < r (1 - 1e-9), so a sphere that only touches a box face does
// not occupy it. Box sizes run geometrically in half-octaves,
//   eps_k = L 2^(-k/2),   k = 0, 1, ...,  while eps_k >= r_min,
// from the aggregate size L (largest side of the spheres' axis-aligned
// bounding box) down to the smallest monomer radius r_min. For each size the
// count N(eps) is the minimum over 8 grid origins (the bounding box's low
// corner shifted by 0 or eps/2 along each axis): the minimal cover removes
// most of the edge effect of a grid cutting the aggregate arbitrarily (so
// N(L) = 1). D_box is the least-squares slope of log N against log(1/eps)
// over all sizes. Needs L >= 8 r_min (at least 7 sizes), else NaN + warning.
// Measured on shapes of known dimension (tests/metrics/test_fractal_dimension.cpp):
// straight chain of 1000 -> 1.068, flat 64 x 64 sheet -> 2.045, compact
// 16^3 cube -> 2.896. The monomers' thickness, resolved at the smallest
// sizes, raises D for a line or sheet; the few, coarsely quantised boxes at
// the largest sizes (a cube in 1, 8, 8, 27... boxes) lower it for a block.
// An elongated compact block is lower still (a 32 x 24 x 20 block gives
// 2.77): at boxes larger than its short sides it looks lower-dimensional.
// compute_metrics() calls it on principal-frame coordinates, so the result
// does not depend on the aggregate's orientation in the file (except for
// shapes with equal principal moments, e.g. a cube, whose principal frame is
// arbitrary: a cube turned off the grid axes gives ~2.5 instead of 2.9).
//
// Mass-radius relation: M(<R) = sum of r_i^3 of the spheres whose centre lies
// within R of the centre of mass; D_mr is the least-squares slope of log M
// against log R over 12 radii spaced geometrically from R_lo = 4 r_mean to
// R_hi = R_g (point-mass radius of gyration of the centres). Needs
// R_hi >= 2 R_lo, else NaN + warning.
#include <span>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace dustagg::metrics {

struct ScalingFit {
  double dimension = 0.0;       // fitted slope (NaN if undefined)
  std::vector<double> scale;    // eps (box counting) or R (mass-radius) [cm]
  std::vector<double> measure;  // N(eps) or M(<R) (in sum r^3 [cm^3])
};

ScalingFit box_counting_dimension(std::span<const Vec3> x, std::span<const double> r,
                                  std::vector<std::string>& warnings);

// `centre`: the centre of mass.
ScalingFit mass_radius_dimension(std::span<const Vec3> x, std::span<const double> r, const Vec3& centre,
                                 std::vector<std::string>& warnings);

// Number of boxes of side eps, grid origin `origin`, that intersect a sphere.
std::size_t occupied_boxes(std::span<const Vec3> x, std::span<const double> r, double eps, const Vec3& origin);

// Least-squares slope of y against x.
double least_squares_slope(std::span<const double> x, std::span<const double> y);

}  // namespace dustagg::metrics
