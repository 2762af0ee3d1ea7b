#include "metrics/ellipsoid.hpp"

#include <cmath>
#include <limits>

namespace dustagg::metrics {

std::array<double, 3> axis_terms(const std::array<double, 3>& alpha) {
  const double sum = alpha[0] + alpha[1] + alpha[2];
  std::array<double, 3> t{alpha[0] + alpha[1] - alpha[2], alpha[0] + alpha[2] - alpha[1],
                          alpha[1] + alpha[2] - alpha[0]};
  for (double& v : t)
    if (!(v > kAxisTolerance * sum)) v = 0.0;
  return t;
}

EquivalentEllipsoid equivalent_ellipsoid(const std::array<double, 3>& alpha, double a_eff,
                                         std::vector<std::string>& warnings) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const auto t = axis_terms(alpha);
  EquivalentEllipsoid e;
  e.a = a_eff * std::sqrt(t[0]);
  e.b = a_eff * std::sqrt(t[1]);
  e.c = a_eff * std::sqrt(t[2]);
  if (e.a > 0.0) {
    e.b_over_a = e.b / e.a;
    e.c_over_a = e.c / e.a;
  } else {
    e.b_over_a = e.c_over_a = nan;
  }
  if (e.c > 0.0) {
    e.porosity = 1.0 - a_eff * a_eff * a_eff / (e.a * e.b * e.c);
  } else {
    e.porosity = nan;
    warnings.emplace_back(
        "equivalent ellipsoid has a zero axis (alpha2 + alpha3 - alpha1 = 0: a point-mass collinear or "
        "coplanar set, e.g. N <= 3): P_abc is undefined (NaN)");
  }
  if (!(e.a > 0.0)) warnings.emplace_back("equivalent ellipsoid has no extent: axis ratios are undefined (NaN)");
  return e;
}

}  // namespace dustagg::metrics
