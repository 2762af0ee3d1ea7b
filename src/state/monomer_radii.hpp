#pragma once
// Monomer radius distributions (SPEC section 1): constant r0, or lognormal
// ln r ~ Normal(mu, sigma) with mu = ln r0 - 1.5 sigma^2 so that <r^3>^(1/3) = r0.
// Drawn directly (Box-Muller), never by rejection.
#include <string>

#include "core/rng.hpp"

namespace dustagg {

struct MonomerRadii {
  enum class Kind { constant, lognormal };
  Kind kind = Kind::lognormal;
  double r0 = 1e-5;     // [cm] (0.1 um): the radius, or <r^3>^(1/3) for lognormal
  double sigma = 0.2;   // lognormal width of ln r [-]

  double mu() const;                 // lognormal location of ln r
  double draw(Rng& rng) const;       // [cm]
  // Largest radius that can reasonably occur (for cell sizes): r0 for
  // constant, exp(mu + 6 sigma) for lognormal.
  double practical_max() const;
};

MonomerRadii::Kind parse_radius_kind(const std::string& key, const std::string& value);
const char* to_string(MonomerRadii::Kind k);
void validate(const MonomerRadii& m);

}  // namespace dustagg
