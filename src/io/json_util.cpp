#include "io/json_util.hpp"

namespace dustagg {
namespace {
nlohmann::ordered_json node_to_json(const toml::node& n) {
  if (const auto* t = n.as_table()) return to_json(*t);
  if (const auto* a = n.as_array()) {
    auto arr = nlohmann::ordered_json::array();
    for (const auto& e : *a) arr.push_back(node_to_json(e));
    return arr;
  }
  if (n.is_floating_point()) return json_number(n.as_floating_point()->get());
  if (n.is_integer()) return n.as_integer()->get();
  if (n.is_boolean()) return n.as_boolean()->get();
  if (n.is_string()) return n.as_string()->get();
  return nullptr;
}
}  // namespace

nlohmann::ordered_json to_json(const toml::table& t) {
  auto obj = nlohmann::ordered_json::object();
  for (const auto& [k, v] : t) obj[std::string(k.str())] = node_to_json(v);
  return obj;
}

namespace {
std::optional<JsonDifference> difference_at(const nlohmann::json& a, const nlohmann::json& b, const std::string& path) {
  if (a == b) return std::nullopt;
  const auto child = [&](const std::string& k) { return path.empty() ? k : path + "." + k; };
  if (a.is_object() && b.is_object()) {
    for (const auto& [k, v] : a.items()) {
      if (!b.contains(k)) return JsonDifference{child(k), v.dump(), "absent"};
      if (auto d = difference_at(v, b.at(k), child(k))) return d;
    }
    for (const auto& [k, v] : b.items())
      if (!a.contains(k)) return JsonDifference{child(k), "absent", v.dump()};
  }
  return JsonDifference{path, a.dump(), b.dump()};
}
}  // namespace

std::optional<JsonDifference> first_difference(const nlohmann::json& a, const nlohmann::json& b) {
  return difference_at(a, b, "");
}

}  // namespace dustagg
