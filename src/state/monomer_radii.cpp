#include "state/monomer_radii.hpp"

#include <cmath>

#include "core/error.hpp"

namespace dustagg {

double MonomerRadii::mu() const { return std::log(r0) - 1.5 * sigma * sigma; }

double MonomerRadii::draw(Rng& rng) const {
  if (kind == Kind::constant) return r0;
  return std::exp(mu() + sigma * rng.normal());
}

double MonomerRadii::practical_max() const {
  return kind == Kind::constant ? r0 : std::exp(mu() + 6.0 * sigma);
}

MonomerRadii::Kind parse_radius_kind(const std::string& key, const std::string& value) {
  if (value == "constant") return MonomerRadii::Kind::constant;
  if (value == "lognormal") return MonomerRadii::Kind::lognormal;
  throw ConfigError(key, "\"" + value + "\"", "allowed: \"constant\", \"lognormal\"");
}

const char* to_string(MonomerRadii::Kind k) {
  return k == MonomerRadii::Kind::constant ? "constant" : "lognormal";
}

void validate(const MonomerRadii& m) {
  if (!std::isfinite(m.r0) || m.r0 <= 0.0)
    throw ConfigError("monomer.r0", number_text(m.r0), "must be a finite radius > 0 [cm]");
  if (!std::isfinite(m.sigma) || m.sigma < 0.0 || m.sigma > 2.0)
    throw ConfigError("monomer.sigma", number_text(m.sigma), "must be in [0, 2]");
}

}  // namespace dustagg
