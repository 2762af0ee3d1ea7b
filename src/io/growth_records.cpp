#include "io/growth_records.hpp"

#include <cmath>

#include "io/json_util.hpp"

namespace dustagg::io {

nlohmann::ordered_json to_json(const CollisionRecord& r) {
  nlohmann::ordered_json j;
  j["index"] = r.index;
  j["speed_cm_s"] = r.speed;
  j["offset_cm"] = r.offset;
  j["target_radius_cm"] = r.target_radius;
  j["simulated_time_s"] = r.simulated_time;
  j["steps"] = r.steps;
  j["retries"] = r.retries;
  j["misses"] = r.misses;
  j["contacts"] = r.contacts;
  j["settled"] = r.settled;
  j["dt_s"] = r.dt;
  return j;
}

CollisionRecord collision_record_from_json(const nlohmann::json& j) {
  CollisionRecord r;
  r.index = j.at("index").get<std::uint32_t>();
  r.speed = j.at("speed_cm_s").get<double>();
  r.offset = j.at("offset_cm").get<double>();
  r.target_radius = j.at("target_radius_cm").get<double>();
  r.simulated_time = j.at("simulated_time_s").get<double>();
  r.steps = j.at("steps").get<std::uint64_t>();
  r.retries = j.at("retries").get<std::uint32_t>();
  r.misses = j.at("misses").get<std::uint32_t>();
  r.contacts = j.at("contacts").get<std::uint32_t>();
  r.settled = j.at("settled").get<bool>();
  r.dt = j.at("dt_s").get<double>();
  return r;
}

nlohmann::ordered_json metrics_json(const SphereStore& s, double density) {
  metrics::MetricsOptions opt;
  opt.density = density;
  const metrics::StructureMetrics m = metrics::compute_metrics(s.pos, s.radius, opt);
  nlohmann::ordered_json j;
  for (const auto& v : metrics::metrics_table(m)) {
    if (std::isnan(v.value)) j[std::string(v.name)] = nullptr;  // undefined (e.g. the Draine test of a degenerate shape)
    else if (v.kind == metrics::MetricKind::boolean) j[std::string(v.name)] = v.value != 0.0;
    else if (v.kind == metrics::MetricKind::integer) j[std::string(v.name)] = static_cast<long long>(v.value);
    else j[std::string(v.name)] = json_number(v.value);
  }
  if (!m.warnings.empty()) j["warnings"] = m.warnings;
  return j;
}

}  // namespace dustagg::io
