#include "io/collision_snapshot_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/byte_stream.hpp"
#include "io/atomic_file.hpp"
#include "io/growth_records.hpp"

namespace dustagg::io {

void write_collision_snapshot(const std::string& path, const CollisionSnapshot& s, nlohmann::ordered_json meta) {
  meta["state_format"] = collision_state_format;
  meta["collision"] = s.index;
  meta["attempt"] = s.attempt;
  meta["steps"] = s.steps;
  meta["record"] = to_json(s.record);
  meta["state_bytes"] = s.state.size();
  meta["state_fingerprint"] = bytes_fingerprint(s.state);
  const std::string text = meta.dump(2) + "\n";
  write_files_atomically({{path, s.state}, {path + ".json", text}});
}

std::optional<CollisionSnapshotFile> read_collision_snapshot(const std::string& path, std::string& why) {
  namespace fs = std::filesystem;
  if (!fs::exists(path) || !fs::exists(path + ".json")) return std::nullopt;
  std::ifstream jin(path + ".json");
  const nlohmann::json j = nlohmann::json::parse(jin, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    why = path + ".json is not JSON";
    return std::nullopt;
  }
  for (const char* key : {"state_format", "collision", "attempt", "steps", "record", "state_bytes", "state_fingerprint"})
    if (!j.contains(key)) {
      why = path + ".json has no \"" + key + "\"";
      return std::nullopt;
    }
  if (!j.at("state_format").is_number_integer() || j.at("state_format").get<int>() != collision_state_format) {
    why = path + " has the state layout " + j.at("state_format").dump() + ", this build reads " +
          std::to_string(collision_state_format);
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  CollisionSnapshotFile f;
  f.snapshot.state = bytes.str();
  if (f.snapshot.state.size() != j.at("state_bytes").get<std::size_t>()) {
    why = path + " has " + std::to_string(f.snapshot.state.size()) + " bytes, its json names " +
          std::to_string(j.at("state_bytes").get<std::size_t>());
    return std::nullopt;
  }
  if (!j.at("state_fingerprint").is_string() ||
      bytes_fingerprint(f.snapshot.state) != j.at("state_fingerprint").get<std::string>()) {
    why = path + " is not the state its json names (torn by a crash, or another file)";
    return std::nullopt;
  }
  f.snapshot.index = j.at("collision").get<std::uint32_t>();
  f.snapshot.attempt = j.at("attempt").get<std::uint32_t>();
  f.snapshot.steps = j.at("steps").get<std::uint64_t>();
  f.snapshot.record = collision_record_from_json(j.at("record"));
  f.meta = j;
  return f;
}

void remove_collision_snapshot(const std::string& path) {
  std::filesystem::remove(path);
  std::filesystem::remove(path + ".json");
}

}  // namespace dustagg::io
