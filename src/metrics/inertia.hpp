#pragma once
// Mass, centre of mass and inertia tensor of a set of homogeneous spheres, and
// its principal moments I1 >= I2 >= I3 (SPEC section 7).
//
//   m_i   = 4/3 pi rho r_i^3                                   [g]
//   a_eff = (sum r_i^3)^(1/3)                                  [cm]
//   I     = sum m_i (|d_i|^2 1 - d_i d_i^T)   (+ 0.4 m_i r_i^2 1 "solid")
//           with d_i = x_i - x_com                              [g cm^2]
//   alpha_k = I_k / (0.4 M a_eff^2)                             [-]
//
// The "solid" convention (default) counts each sphere's own moment 0.4 m r^2;
// "point_mass" drops it, as the reference analysis scripts do. The two agree
// to O(N^(-2/3)) for N equal spheres (the self term is r^2/a_eff^2 = N^(-2/3)
// in units of alpha).
//
// Limits: spheres are assumed not to overlap (overlap volume is counted twice).
#include <array>
#include <span>
#include <vector>

#include "core/vec3.hpp"

namespace dustagg::metrics {

enum class InertiaConvention { solid, point_mass };

struct MassProperties {
  double volume = 0.0;            // sum 4/3 pi r_i^3 [cm^3]
  double mass = 0.0;              // M [g]
  double a_eff = 0.0;             // volume-equivalent radius [cm]
  Vec3 centre_of_mass;            // [cm]
  std::array<std::array<double, 3>, 3> tensor{};  // about the centre of mass [g cm^2]
  std::array<double, 3> moments{};                 // I1 >= I2 >= I3 [g cm^2]
  // Unit principal axes, same order as moments. Sign convention: the third
  // moment of the mass distribution along each axis is >= 0, so the frame
  // turns with the aggregate (rotation invariant wherever the moments are
  // distinct and the distribution is not mirror-symmetric along that axis).
  std::array<Vec3, 3> axes{};
  std::array<double, 3> alpha{};                   // I_k / (0.4 M a_eff^2) [-]
};

// Throws std::invalid_argument for empty input, mismatched sizes, non-finite
// positions, radii that are not finite and > 0, or density not > 0.
MassProperties mass_properties(std::span<const Vec3> x, std::span<const double> r, double density,
                               InertiaConvention convention);

// Coordinates of the sphere centres in the principal frame of `mp`
// (origin at the centre of mass, axis k along mp.axes[k]).
std::vector<Vec3> to_principal_frame(std::span<const Vec3> x, const MassProperties& mp);

}  // namespace dustagg::metrics
