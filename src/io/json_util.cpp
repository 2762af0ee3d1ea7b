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

}  // namespace dustagg
