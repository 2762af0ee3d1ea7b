#include "io/aggregate_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "core/error.hpp"
#include "io/aggregate_text_reader.hpp"
#include "io/atomic_file.hpp"

namespace dustagg::io {

std::string format_aggregate(const SphereStore& s) {
  std::string out = std::string("# ") + aggregate_columns + "\n";
  char buf[512];
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3 &x = s.pos[i], &v = s.vel[i], &w = s.omega[i];
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %d\n", x.x, x.y,
                  x.z, s.radius[i], s.mass[i], v.x, v.y, v.z, w.x, w.y, w.z, s.body[i]);
    out += buf;
  }
  return out;
}

void write_aggregate(const std::string& path, const SphereStore& s, const nlohmann::ordered_json& metadata) {
  // Both written and flushed first, then renamed back to back, the state first:
  // readers (and --resume) take the metadata as the word on what the state
  // is, and check them against each other.
  const std::string state = format_aggregate(s), meta = metadata.dump(2) + "\n";
  write_files_atomically({{path, state}, {path + ".json", meta}});
}

void write_checkpoint(const std::string& path, const SphereStore& s, const nlohmann::ordered_json& metadata,
                      bool keep_previous) {
  namespace fs = std::filesystem;
  if (keep_previous && fs::exists(path) && fs::exists(path + ".json")) {
    const std::string prev = previous_checkpoint(path);
    std::error_code ec;
    for (const std::string& p : {prev + ".json", prev}) fs::remove(p, ec);  // a crash here leaves PATH whole
    fs::create_hard_link(path, prev, ec);
    if (!ec) fs::create_hard_link(path + ".json", prev + ".json", ec);
    if (ec) fs::remove(prev, ec);  // no pair rather than half of one
  }
  write_aggregate(path, s, metadata);
}

SphereStore read_aggregate_state(const std::string& path, double density) {
  const AggregateText t = read_aggregate_text(path);
  std::map<std::string, std::size_t> col;
  for (std::size_t c = 0; c < t.columns.size(); ++c) col[t.columns[c]] = c;
  for (const char* name : {"vx", "vy", "vz", "wx", "wy", "wz"})
    if (!col.count(name))
      throw AggregateFileError(path, 1, std::string("column '") + name + "' missing: not a dustagg state file (" +
                                            aggregate_columns + ")");
  // every value of a state is finite, and a body id a whole number >= -1
  auto value = [&](const char* name, std::size_t i) { return finite_value(t, path, name, i); };
  SphereStore s;
  s.reserve(t.x.size());
  for (std::size_t i = 0; i < t.x.size(); ++i) {
    int body = -1;
    if (col.count("body")) {
      const double b = value("body", i);
      if (b != std::floor(b) || b < -1.0 || b > 2.0e9)
        throw AggregateFileError(path, t.line[i], "column 'body': " + number_text(b) +
                                                      " is not a body id (a whole number >= -1; -1: a free sphere)");
      body = static_cast<int>(b);
    }
    s.add(t.x[i], t.r[i], density, {value("vx", i), value("vy", i), value("vz", i)},
          {value("wx", i), value("wy", i), value("wz", i)}, body);
  }
  return s;
}

}  // namespace dustagg::io
