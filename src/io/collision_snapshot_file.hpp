#pragma once
// The collision in progress of a stopped growth (growth/collision.hpp,
// CollisionSnapshot), beside its stage checkpoint:
//   PATH        the engine's and the settle criterion's state, raw bytes of
//               this build on this machine (core/byte_stream.hpp);
//   PATH.json   which collision, attempt and step it is, the record of the
//               attempts before, and what the caller adds (the checkpoint it
//               belongs to, the configuration, wall and CPU time so far).
// Both are written atomically, the state first, so a crash leaves the pair
// whole or a new state beside the json of an older one; the json's
// fingerprint of its state tells them apart (and the collision is then run
// again from its start, which gives the same result, later).
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "growth/collision.hpp"

namespace dustagg::io {

// The layout of the state's bytes; a file of another layout is not read.
// Raise it whenever what Engine, SettleCriterion or their parts save changes
// (test CollisionSnapshot.ItsLayoutChangesOnlyWithTheStateFormat pins the
// state's size per format, and fails on a change of size until it is raised).
inline constexpr int collision_state_format = 1;

void write_collision_snapshot(const std::string& path, const CollisionSnapshot& s, nlohmann::ordered_json meta);

struct CollisionSnapshotFile {
  CollisionSnapshot snapshot;
  nlohmann::json meta;  // all of PATH.json
};

// Nothing if PATH or PATH.json is missing. A pair that is not one (not JSON,
// keys missing, another state_format, the state's size or fingerprint not the one its json names) gives the reason
// in `why` and nothing else.
std::optional<CollisionSnapshotFile> read_collision_snapshot(const std::string& path, std::string& why);

void remove_collision_snapshot(const std::string& path);

}  // namespace dustagg::io
