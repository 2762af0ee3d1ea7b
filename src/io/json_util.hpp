#pragma once
// JSON helpers shared by the command outputs: NaN and infinity become null
// (JSON has no such numbers), and a TOML table converts to a JSON object.
#include <cmath>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

namespace dustagg {

inline nlohmann::ordered_json json_number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

nlohmann::ordered_json to_json(const toml::table& t);

}  // namespace dustagg
