#include "metrics/shape.hpp"

#include <cmath>
#include <limits>

#include "metrics/ellipsoid.hpp"

namespace dustagg::metrics {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

double asymmetry(const std::array<double, 3>& alpha, std::vector<std::string>& warnings) {
  const double den = axis_terms(alpha)[2];  // alpha2 + alpha3 - alpha1, zeroed below tolerance
  if (!(den > 0.0)) {
    warnings.emplace_back("alpha2 + alpha3 - alpha1 = 0 (point-mass collinear or coplanar set): asymmetry A is "
                          "undefined (NaN)");
    return nan;
  }
  return std::sqrt(alpha[0] / den);
}

double stretch(const std::array<double, 3>& alpha, std::vector<std::string>& warnings) {
  const double sum = alpha[0] + alpha[1] + alpha[2];
  if (!(alpha[2] > kAxisTolerance * sum)) {
    warnings.emplace_back("alpha3 = 0 (point-mass collinear set): stretch S is undefined (NaN)");
    return nan;
  }
  return alpha[1] / std::sqrt(alpha[0] * alpha[2]);
}

DraineConstraint draine_constraint(double asymmetry, double P_abc) {
  DraineConstraint d;
  if (!std::isfinite(asymmetry) || !std::isfinite(P_abc) || !(P_abc < 1.0)) {
    d.threshold = d.margin = nan;
    d.satisfied = false;
    return d;
  }
  d.threshold = 1.0 + 0.49 / std::pow(1.0 - P_abc, 4.0 / 3.0);
  d.margin = asymmetry - d.threshold;
  d.satisfied = d.margin >= 0.0;
  return d;
}

}  // namespace dustagg::metrics
