#pragma once
// JSON helpers shared by the command outputs: NaN and infinity become null
// (JSON has no such numbers), a TOML table converts to a JSON object, and
// two configurations are compared key by key.
#include <cmath>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

namespace dustagg {

inline nlohmann::ordered_json json_number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

nlohmann::ordered_json to_json(const toml::table& t);

// The first place where two JSON values differ: the key path ("a.b.c"; empty
// for the values themselves) and the two values there, dumped ("absent" for a
// missing key). Objects are compared key by key, in a's order, then b's extra
// keys. nullopt when they are equal.
struct JsonDifference {
  std::string path, a, b;
};
std::optional<JsonDifference> first_difference(const nlohmann::json& a, const nlohmann::json& b);

}  // namespace dustagg
