#pragma once
// Equivalent ellipsoid: the uniform ellipsoid with the aggregate's mass and
// principal moments (SPEC section 7). Its largest moment I1 is about its
// shortest axis, so
//   a = a_eff sqrt(alpha1 + alpha2 - alpha3)   (longest)
//   b = a_eff sqrt(alpha1 + alpha3 - alpha2)
//   c = a_eff sqrt(alpha2 + alpha3 - alpha1)   (shortest),   a >= b >= c,
//   P_abc = 1 - a_eff^3 / (a b c).
// (For a uniform ellipsoid I_a = M (b^2 + c^2)/5 etc.; solving for the axes
// with alpha = I/(0.4 M a_eff^2) gives the lines above.)
//
// Degenerate input: in the solid convention every axis term is > 0 (the self
// moment adds 0.4 sum m r^2 to I2 + I3 - I1 >= 0). In the point-mass
// convention a collinear or coplanar set (always so for N <= 3) has
// alpha2 + alpha3 - alpha1 = 0 exactly (perpendicular-axis theorem); any axis
// term <= kAxisTolerance * (alpha1 + alpha2 + alpha3) is treated as zero: that
// axis is 0, and P_abc and the axis ratios that need it are NaN with a warning.
#include <array>
#include <string>
#include <vector>

namespace dustagg::metrics {

// Relative size below which an axis term alpha_i + alpha_j - alpha_k counts as 0.
inline constexpr double kAxisTolerance = 1e-10;

struct EquivalentEllipsoid {
  double a = 0.0, b = 0.0, c = 0.0;   // semi-axes, a >= b >= c [cm]
  double b_over_a = 0.0, c_over_a = 0.0;
  double porosity = 0.0;              // P_abc [-]
};

// alpha: I1>=I2>=I3 in units of 0.4 M a_eff^2. Appends to `warnings` where a
// value is undefined.
EquivalentEllipsoid equivalent_ellipsoid(const std::array<double, 3>& alpha, double a_eff,
                                         std::vector<std::string>& warnings);

// The three axis terms (alpha1+alpha2-alpha3, alpha1+alpha3-alpha2,
// alpha2+alpha3-alpha1), with terms at or below the tolerance set to 0.
std::array<double, 3> axis_terms(const std::array<double, 3>& alpha);

}  // namespace dustagg::metrics
