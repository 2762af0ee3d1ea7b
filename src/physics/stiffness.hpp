#pragma once
// Per-collision stiffness rule and the reference time-step rule (SPEC 2, 3).
#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "physics/contact_params.hpp"
#include "physics/van_der_waals.hpp"

namespace dustagg {

struct StiffnessRule {
  double kappa = 3000.0;      // [-]
  double dmax = 0.1;          // largest compression as a fraction of r [-]
  double v_floor = 1.0;       // v_eff = max(v, v_floor) [cm/s]
};

// k_in = kappa (4 pi rho / 3) r_max v_eff^2 / dmax^2   [g/s^2]
inline double stiffness_k_in(const StiffnessRule& s, double density, double r_max, double speed) {
  const double v = std::max(speed, s.v_floor);
  return s.kappa * (4.0 * constants::pi * density / 3.0) * r_max * v * v / (s.dmax * s.dmax);
}

// dt = c sqrt(m_min / k_eff), k_eff = max(F_vdw(h_min; r_max, r_min), k_in dmax r_min) / (dmax r_min)
inline double reference_time_step(double c, const ContactParams& p, double dmax, double r_min,
                                  double r_max, double m_min) {
  const double f_vdw = p.cohesion ? vdw::force(p.h_min, r_max, r_min, p.hamaker) : 0.0;
  const double k_eff = std::max(f_vdw, p.k_in * dmax * r_min) / (dmax * r_min);
  return c * std::sqrt(m_min / k_eff);
}

}  // namespace dustagg
