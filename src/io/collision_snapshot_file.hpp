#pragma once
// The collision in progress of a stopped growth (growth/collision.hpp,
// CollisionSnapshot), beside its stage checkpoint:
//   PATH        the engine's and the settle criterion's state, raw bytes of
//               this build on this machine (core/byte_stream.hpp);
//   PATH.json   which collision, attempt and step it is, the record of the
//               attempts before, and what the caller adds (the checkpoint it
//               belongs to, the configuration, wall and CPU time so far).
// A new pair replaces the old one in three steps, each a rename, so that a
// crash (SIGKILL, a lost node) at any point leaves a whole pair on disk:
//   1. the new state is written beside the old as next_collision_state(PATH);
//   2. PATH.json is replaced by the new one (its fingerprint: the new state's);
//   3. next_collision_state(PATH) is renamed over PATH.
// The reader takes whichever of PATH and next_collision_state(PATH) has the
// fingerprint PATH.json names: after 1 the old PATH, after 2 the new next.
// A save that finds the pair of one stopped after 2 (a crash, or a failed
// rename, which a timed save only warns about) does that one's step 3 first,
// so that its own step 1 never writes over the state the json names.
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

inline std::string next_collision_state(const std::string& path) { return path + ".next"; }

void write_collision_snapshot(const std::string& path, const CollisionSnapshot& s, nlohmann::ordered_json meta);

struct CollisionSnapshotFile {
  CollisionSnapshot snapshot;
  nlohmann::json meta;  // all of PATH.json
  std::string state_file;  // the one of PATH and next_collision_state(PATH) that held the state
};

// Nothing if PATH.json is missing, or both PATH and next_collision_state(PATH).
// A pair that is not one (not JSON, keys missing, another state_format, no
// state of the size and fingerprint its json names) gives the reason in `why`
// and nothing else.
std::optional<CollisionSnapshotFile> read_collision_snapshot(const std::string& path, std::string& why);

// Removes PATH.json first (no pair is left named), then both states. Best
// effort: a file that cannot be removed is left, which ends nothing, since a
// pair left behind belongs to no later checkpoint (its json names the one it
// was saved beside) and a resume leaves such a pair alone with a message.
void remove_collision_snapshot(const std::string& path);

}  // namespace dustagg::io
