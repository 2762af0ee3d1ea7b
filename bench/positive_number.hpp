#pragma once
// A command-line value that must be a finite positive number (the study
// tools' --speed, --time, --snapshot-every, --criterion parts).
#include <cmath>
#include <cstdlib>
#include <string>

#include "core/error.hpp"

namespace dustagg::bench {

inline double parse_positive(const std::string& key, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(v > 0.0) || !std::isfinite(v))
    throw ConfigError(key, text, "must be a positive number");
  return v;
}

}  // namespace dustagg::bench
