#include "io/library_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/aggregate_text_reader.hpp"
#include "io/atomic_file.hpp"
#include "state/sphere_store.hpp"

namespace dustagg::io {

std::string library_aggregate_path(const std::string& dir, std::size_t k) {
  char name[64];
  std::snprintf(name, sizeof name, "aggregate_%03zu.txt", k + 1);
  return (std::filesystem::path(dir) / name).string();
}

std::string format_library_aggregate(const LibraryAggregate& a, double density) {
  std::string out = "# stage x y z r m vx vy vz wx wy wz body\n";
  char buf[512];
  for (std::size_t m = 0; m < a.stages.size(); ++m) {
    const Projectile& p = a.stages[m];
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 &x = p.pos[i], &v = p.vel[i], &w = p.omega[i];
      std::snprintf(buf, sizeof buf, "%zu %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g -1\n", m + 1,
                    x.x, x.y, x.z, p.radius[i], sphere_mass(p.radius[i], density), v.x, v.y, v.z, w.x, w.y, w.z);
      out += buf;
    }
  }
  return out;
}

void write_library_stages(const std::string& path, const LibraryAggregate& a, double density) {
  write_file_atomically(path, format_library_aggregate(a, density));
}

LibraryAggregate read_library_aggregate(const std::string& path) {
  const AggregateText t = read_aggregate_text(path);
  std::map<std::string, std::size_t> col;
  for (std::size_t c = 0; c < t.columns.size(); ++c) col[t.columns[c]] = c;
  for (const char* name : {"stage", "vx", "vy", "vz", "wx", "wy", "wz"})
    if (!col.count(name)) throw AggregateFileError(path, 1, std::string("column '") + name + "' missing: not a library file");
  auto value = [&](const char* name, std::size_t i) { return finite_value(t, path, name, i); };
  LibraryAggregate a;
  for (std::size_t i = 0; i < t.x.size(); ++i) {
    // the stage of each sphere: the current one, or the next (they count up from 1, each one whole)
    const double stage = value("stage", i);
    const double current = static_cast<double>(a.stages.size());
    if (!((stage == current && current >= 1.0) || stage == current + 1.0))
      throw AggregateFileError(path, t.line[i], "column 'stage': " + number_text(stage) + " after stage " +
                                                    number_text(current) +
                                                    " (stages count up from 1, one after another)");
    if (stage == current + 1.0) a.stages.emplace_back();
    Projectile& p = a.stages.back();
    p.pos.push_back(t.x[i]);
    p.radius.push_back(t.r[i]);
    p.vel.push_back({value("vx", i), value("vy", i), value("vz", i)});
    p.omega.push_back({value("wx", i), value("wy", i), value("wz", i)});
  }
  return a;
}

FragmentLibrary read_library(const std::string& dir, double /*density*/) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir))
    throw ConfigError("growth.library", "\"" + dir + "\"", "no such library directory (make one with dustagg library)");
  FragmentLibrary lib;
  lib.source = dir;
  for (std::size_t k = 0;; ++k) {
    const std::string path = library_aggregate_path(dir, k);
    if (!fs::exists(path)) break;
    LibraryAggregate a = read_library_aggregate(path);
    for (std::size_t m = 0; m < a.stages.size(); ++m)
      if (a.stages[m].size() != m + 1)
        throw AggregateFileError(path, 0, "stage " + std::to_string(m + 1) + " holds " +
                                              std::to_string(a.stages[m].size()) + " spheres, not " + std::to_string(m + 1));
    lib.aggregates.push_back(std::move(a));
  }
  if (lib.aggregates.empty())
    throw ConfigError("growth.library", "\"" + dir + "\"", "holds no aggregate_001.txt (make one with dustagg library)");
  // A library still being grown (or with a task that failed) would give
  // growths that depend on when they ran: all its aggregates or none.
  if (const fs::path meta = fs::path(dir) / "library.json"; fs::exists(meta)) {
    std::ifstream in(meta);
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    const long count = j.is_object() ? j.value("count", 0L) : 0L;
    if (count > 0 && lib.aggregates.size() < static_cast<std::size_t>(count))
      throw ConfigError("growth.library", "\"" + dir + "\"",
                        "holds " + std::to_string(lib.aggregates.size()) + " of the " + std::to_string(count) +
                            " aggregates its library.json names (" + library_aggregate_path(dir, lib.aggregates.size()) +
                            " is missing): finish it with dustagg library (the same --count, --size and "
                            "configuration) before growing from it");
  }
  return lib;
}

std::optional<FragmentLibrary> library_for(const GrowthPlan& plan, const std::string& dir, double density) {
  if (plan.M <= 1) return std::nullopt;
  FragmentLibrary lib = read_library(dir, density);
  if (plan.M > lib.max_stage())
    throw ConfigError("growth.M", std::to_string(plan.M),
                      "is larger than the library's size " + std::to_string(lib.max_stage()) + " (" + dir + ")");
  return lib;
}

}  // namespace dustagg::io
