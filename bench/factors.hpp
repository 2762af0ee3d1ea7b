#pragma once
// --factors F1,F2,...: the time-step factors (multiples of engine.c) that
// closure_study and creep_study run, the first the reference.
#include <cstddef>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace dustagg::bench {

// Positive numbers separated by commas, at least `at_least` of them.
inline std::vector<double> parse_factors(const std::string& s, std::size_t at_least) {
  std::vector<double> f;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0' || !(v > 0.0))
      throw ConfigError("--factors", s, "a comma-separated list of positive numbers, e.g. 1,0.5,2");
    f.push_back(v);
  }
  if (f.size() < at_least)
    throw ConfigError("--factors", s, "at least " + std::to_string(at_least) + " factor(s), the first the reference");
  return f;
}

}  // namespace dustagg::bench
