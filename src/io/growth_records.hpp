#pragma once
// JSON for growth metadata: collision records (both ways, exact round trip,
// for resuming), structure metrics, and the whole sidecar of a grown aggregate.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "growth/collision.hpp"
#include "metrics/aggregate_metrics.hpp"
#include "state/sphere_store.hpp"

namespace dustagg::io {

nlohmann::ordered_json to_json(const CollisionRecord& r);
CollisionRecord collision_record_from_json(const nlohmann::json& j);
nlohmann::ordered_json metrics_json(const SphereStore& s, double density);

}  // namespace dustagg::io
