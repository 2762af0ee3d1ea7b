#pragma once
// Gyration-radius porosity (SPEC section 7, Kataoka et al. "KBM"):
//   R_KBM = sqrt(5/3) R_g = a_eff sqrt((alpha1 + alpha2 + alpha3) / 3)
//   P_KBM = 1 - (a_eff / R_KBM)^3.
// R_g here is the radius of gyration of the convention's tensor:
// trace(I) = 2 M R_g^2. For a uniform ball of radius R, R_KBM = R.
// Degenerate: R_KBM = 0 (one point mass) gives P_KBM = NaN with a warning.
#include <array>
#include <string>
#include <vector>

namespace dustagg::metrics {

struct GyrationPorosity {
  double R_g = 0.0;     // radius of gyration [cm]
  double R_KBM = 0.0;   // [cm]
  double P_KBM = 0.0;   // [-]
};

GyrationPorosity gyration_porosity(const std::array<double, 3>& alpha, double a_eff,
                                   std::vector<std::string>& warnings);

}  // namespace dustagg::metrics
