#include "metrics/gyration.hpp"

#include <cmath>
#include <limits>

namespace dustagg::metrics {

GyrationPorosity gyration_porosity(const std::array<double, 3>& alpha, double a_eff,
                                   std::vector<std::string>& warnings) {
  GyrationPorosity g;
  const double mean_alpha = (alpha[0] + alpha[1] + alpha[2]) / 3.0;
  g.R_KBM = a_eff * std::sqrt(mean_alpha);
  g.R_g = g.R_KBM * std::sqrt(3.0 / 5.0);
  if (g.R_KBM > 0.0) {
    const double q = a_eff / g.R_KBM;
    g.P_KBM = 1.0 - q * q * q;
  } else {
    g.P_KBM = std::numeric_limits<double>::quiet_NaN();
    warnings.emplace_back("radius of gyration is 0 (a single point mass): P_KBM is undefined (NaN)");
  }
  return g;
}

}  // namespace dustagg::metrics
