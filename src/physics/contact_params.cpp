#include "physics/contact_params.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace dustagg {
namespace {
void require_positive(const char* key, double v) { dustagg::require_positive(std::string("contact.") + key, v); }
void require_non_negative(const char* key, double v) { dustagg::require_non_negative(std::string("contact.") + key, v); }
}  // namespace

double ContactParams::tangential_damping_ratio() const {
  const double l = std::log(std::sqrt(k_out_over_k_in));  // ln eps <= 0
  return -l / std::sqrt(M_PI * M_PI + l * l);
}

void validate(const ContactParams& p) {
  require_non_negative("hamaker", p.hamaker);
  require_positive("h_min", p.h_min);
  require_positive("k_in", p.k_in);
  if (!std::isfinite(p.k_out_over_k_in) || p.k_out_over_k_in <= 0.0 || p.k_out_over_k_in > 1.0)
    throw ConfigError("contact.k_out_over_k_in", number_text(p.k_out_over_k_in),
                      "must be in (0, 1]: k_out may not exceed k_in (restitution <= 1)");
  require_non_negative("mu_s", p.mu_s);
  require_non_negative("mu_r", p.mu_r);
}

}  // namespace dustagg
