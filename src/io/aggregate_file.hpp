#pragma once
// dustagg's aggregate files. PATH is plain text, one sphere per line:
//   # x y z r m vx vy vz wx wy wz body
//   x y z [cm], r [cm], m [g], v [cm/s], w [rad/s], body (owning rigid body, -1: free)
// numbers with 17 significant digits (bit-exact round trip), readable with
//   numpy.genfromtxt(PATH, names=True)   or   numpy.loadtxt(PATH)
// and PATH.json beside it holds the metadata (program version, full resolved
// configuration, seed, per-collision records, structure metrics). Both are
// written atomically.
#include <string>

#include <nlohmann/json.hpp>

#include "state/sphere_store.hpp"

namespace dustagg::io {

inline constexpr const char* aggregate_columns = "x y z r m vx vy vz wx wy wz body";

std::string format_aggregate(const SphereStore& s);
void write_aggregate(const std::string& path, const SphereStore& s, const nlohmann::ordered_json& metadata);

// A checkpoint: write_aggregate, keeping (with keep_previous) the pair it
// replaces as previous_checkpoint(path) and its .json, hard links made before
// the renames. A crash between the two renames leaves PATH's state and
// metadata of different stages; the previous pair is then whole. Best effort:
// where the file system has no hard links there is no previous pair.
// keep_previous = false when PATH's pair is not whole (a run resumed from the
// previous one), which must not replace it.
void write_checkpoint(const std::string& path, const SphereStore& s, const nlohmann::ordered_json& metadata,
                      bool keep_previous);
inline std::string previous_checkpoint(const std::string& path) { return path + ".prev"; }

// Reads the full state back (the density recomputes masses exactly as they
// were made). Errors name the file and line.
SphereStore read_aggregate_state(const std::string& path, double density);

}  // namespace dustagg::io
