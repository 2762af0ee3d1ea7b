#include "io/collision_snapshot_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/byte_stream.hpp"
#include "io/atomic_file.hpp"
#include "io/growth_records.hpp"

namespace dustagg::io {

namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// A save that stopped between its steps 2 and 3 (a crash, or a rename that
// failed and was only warned about) left PATH.json naming the state in
// next_collision_state(PATH): its step 3 is done here, before the next save's
// step 1 would write over the only state the json names.
void finish_stopped_save(const std::string& path) {
  const std::string next = next_collision_state(path);
  if (!std::filesystem::exists(next)) return;
  std::string why;
  const std::optional<CollisionSnapshotFile> f = read_collision_snapshot(path, why);
  if (f && f->state_file == next) rename_over(next, path);
}

}  // namespace

void write_collision_snapshot(const std::string& path, const CollisionSnapshot& s, nlohmann::ordered_json meta) {
  meta["state_format"] = collision_state_format;
  meta["collision"] = s.index;
  meta["attempt"] = s.attempt;
  meta["steps"] = s.steps;
  meta["record"] = to_json(s.record);
  meta["state_bytes"] = s.state.size();
  meta["state_fingerprint"] = bytes_fingerprint(s.state);
  const std::string text = meta.dump(2) + "\n";
  const std::string next = next_collision_state(path);
  finish_stopped_save(path);
  write_file_atomically(next, s.state);
  write_file_atomically(path + ".json", text);
  rename_over(next, path);
}

std::optional<CollisionSnapshotFile> read_collision_snapshot(const std::string& path, std::string& why) {
  namespace fs = std::filesystem;
  const std::string next = next_collision_state(path);
  if (!fs::exists(path + ".json") || (!fs::exists(path) && !fs::exists(next))) return std::nullopt;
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
  if (!j.at("state_bytes").is_number_unsigned() || !j.at("state_fingerprint").is_string()) {
    why = path + ".json's state_bytes or state_fingerprint is not one";
    return std::nullopt;
  }
  const std::size_t bytes = j.at("state_bytes").get<std::size_t>();
  const std::string print = j.at("state_fingerprint").get<std::string>();
  CollisionSnapshotFile f;
  for (const std::string& candidate : {path, next}) {  // see the header: after a crash, either
    if (!fs::exists(candidate)) continue;
    std::string state = read_bytes(candidate);
    if (state.size() == bytes && bytes_fingerprint(state) == print) {
      f.snapshot.state = std::move(state);
      f.state_file = candidate;
      break;
    }
  }
  if (f.state_file.empty()) {
    why = path + " is not the state its json names (" + std::to_string(bytes) +
          " bytes and its fingerprint; neither is " + next + "): torn, or another file";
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
  std::error_code ignored;  // best effort (see the header)
  std::filesystem::remove(path + ".json", ignored);
  std::filesystem::remove(path, ignored);
  std::filesystem::remove(next_collision_state(path), ignored);
}

}  // namespace dustagg::io
