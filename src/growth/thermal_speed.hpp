#pragma once
// Maxwell-Boltzmann speeds (SPEC section 5): the speed of a particle of mass m
// [g] at temperature T [K] is |v| with each component Normal(0, a^2),
// a = sqrt(k_B T / m). Mean sqrt(8 k_B T/(pi m)), rms sqrt(3 k_B T / m).
#include <cmath>

#include "core/constants.hpp"
#include "core/rng.hpp"

namespace dustagg {

inline double maxwell_speed(Rng& rng, double temperature, double mass) {
  const double a = std::sqrt(constants::k_boltzmann * temperature / mass);
  const double x = rng.normal(), y = rng.normal(), z = rng.normal();
  return a * std::sqrt(x * x + y * y + z * z);
}

}  // namespace dustagg
