#pragma once
// Shape parameters of the equivalent ellipsoid (SPEC section 7, after Draine):
//   asymmetry  A = sqrt(alpha1 / (alpha2 + alpha3 - alpha1))   (1 for a sphere)
//   stretch    S = alpha2 / sqrt(alpha1 alpha3)
//              (S > 1 prolate, 1/sqrt2 < S < 1 oblate, 1 for a sphere)
// Draine's polarization constraint: an aggregate is compatible with observed
// interstellar polarization when
//   A >= A_min(P_abc) = 1 + 0.49 / (1 - P_abc)^(4/3);
// the margin is A - A_min (>= 0: satisfied).
// Degenerate: A is NaN (with a warning) when alpha2 + alpha3 - alpha1 is zero
// within ellipsoid.hpp's tolerance; S is NaN when alpha1 alpha3 = 0; the
// constraint is then undefined (margin NaN, satisfied = false).
#include <array>
#include <string>
#include <vector>

namespace dustagg::metrics {

double asymmetry(const std::array<double, 3>& alpha, std::vector<std::string>& warnings);
double stretch(const std::array<double, 3>& alpha, std::vector<std::string>& warnings);

struct DraineConstraint {
  double threshold = 0.0;   // A_min(P_abc)
  double margin = 0.0;      // A - A_min
  bool satisfied = false;   // margin >= 0 (false when undefined)
};

DraineConstraint draine_constraint(double asymmetry, double P_abc);

}  // namespace dustagg::metrics
