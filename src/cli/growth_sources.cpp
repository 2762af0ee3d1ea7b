#include "cli/growth_sources.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/byte_stream.hpp"
#include "core/error.hpp"
#include "growth/projectile.hpp"
#include "io/aggregate_file.hpp"
#include "io/collision_snapshot_file.hpp"
#include "io/growth_records.hpp"
#include "io/json_util.hpp"
#include "io/library_file.hpp"

namespace dustagg::cli {
namespace {

// A state and sidecar that are not of one stage (a crash between their two
// renames), or a sidecar that is not one: the checkpoint before it may be whole.
struct TornState : ConfigError {
  using ConfigError::ConfigError;
};

// Where a run's starting state comes from: its own checkpoint (--resume), a
// grown aggregate of a smaller N (--extend), or, with --resume, the finished
// growth itself (then there is nothing left to do). Errors about it name the option.
enum class Source { checkpoint, extension, finished };
const char* continuation_option(Source from) { return from == Source::extension ? "--extend" : "--resume"; }

// A grown state and its sidecar, checked against this run's configuration.
Checkpoint load_state(const std::string& path, const GrowthRunOptions& opt, double density, Source from) {
  const std::string key = continuation_option(from);
  const bool extension = from == Source::extension;
  std::ifstream in(path + ".json");
  if (!in) throw ConfigError(key, "\"" + path + ".json\"", "cannot read the sidecar of " + path);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("config") || !j.contains("projectiles_used") ||
      !j.contains("collisions"))
    throw TornState(key, "\"" + path + ".json\"",
                    "is not the sidecar of a dustagg growth (not JSON, or config, projectiles_used or collisions "
                        "missing): torn by a crash or another file; remove it and " + path + " to start again");
  nlohmann::json here = opt.config, there = j.at("config");
  if (extension)  // the target and the output may differ; nothing random depends on them
    for (nlohmann::json* c : {&here, &there}) {
      (*c)["growth"].erase("N");
      (*c)["growth"].erase("C");
      (*c)["output"].erase("path");
    }
  const char* what = from == Source::extension  ? "the growth in it"
                     : from == Source::finished ? "the finished growth in it"
                                                : "the checkpoint";
  const char* there_name = from == Source::checkpoint ? " in the checkpoint); " : " in it); ";
  const char* allowed = from == Source::extension  ? "only growth.N, growth.C and output.path may differ"
                        : from == Source::finished ? "remove it or choose another output.path"
                                                   : "remove it (and its .json) to start again";
  if (const auto d = first_difference(here, there))
    throw ConfigError(key, "\"" + path + "\"",
                      std::string(what) + " was made with a different configuration (" + d->path + " is " + d->a +
                          " here, " + d->b + there_name + allowed);
  Checkpoint cp;
  cp.path = path;
  GrowthState& st = cp.state;
  cp.wall = j.value("wall_time_s", 0.0);
  if (const auto cpu = j.find("cpu_time_s"); cpu != j.end() && cpu->is_number()) cp.cpu = cpu->get<double>();
  st.aggregate = io::read_aggregate_state(path, density);
  st.projectiles_used = j.at("projectiles_used").get<std::uint32_t>();
  for (const auto& r : j.at("collisions")) st.records.push_back(io::collision_record_from_json(r));
  // state and metadata must be of the same stage (a crash between their two
  // atomic writes leaves them apart)
  const auto m = j.at("config").at("growth").at("M").get<std::size_t>();
  if (st.aggregate.size() != st.projectiles_used * m || st.records.size() + 1 != st.projectiles_used)
    throw TornState(key, "\"" + path + "\"",
                    "its state (" + std::to_string(st.aggregate.size()) + " spheres) and metadata (" +
                        std::to_string(st.projectiles_used) +
                        " projectiles) disagree: it was torn by a crash; remove it and start again");
  return cp;
}

}  // namespace

std::string checkpoint_fingerprint(const SphereStore& s) {
  ByteWriter w;
  w.put(s.pos);
  w.put(s.radius);
  w.put(s.mass);
  w.put(s.vel);
  w.put(s.omega);
  w.put(s.body);
  return bytes_fingerprint(w.bytes());
}

std::optional<InProgress> load_in_progress(const std::string& path, const GrowthRunOptions& opt,
                                           const GrowthState& cp, const std::string& cp_print) {
  std::string why;
  std::optional<io::CollisionSnapshotFile> f = io::read_collision_snapshot(path, why);
  if (f) {
    const nlohmann::json& m = f->meta;
    const auto d = m.contains("config") ? first_difference(nlohmann::json(opt.config), m.at("config")) : std::nullopt;
    if (!m.contains("config")) why = "it names no configuration";
    else if (d) why = "it was made with another configuration (" + d->path + " is " + d->a + " here, " + d->b + " there)";
    else if (m.value("projectiles_used", 0u) != cp.projectiles_used || f->snapshot.index != cp.projectiles_used ||
             m.value("checkpoint", std::string()) != cp_print)
      why = "it is not of the collision after the checkpoint (stage " + std::to_string(cp.projectiles_used) + ")";
  }
  if (!why.empty()) {
    if (!opt.quiet)
      std::fprintf(stderr, "%s %s is left alone (%s): collision %u runs again from its start\n", opt.label.c_str(),
                   path.c_str(), why.c_str(), cp.projectiles_used);
    return std::nullopt;
  }
  if (!f) return std::nullopt;
  InProgress p;
  p.snapshot = std::move(f->snapshot);
  p.wall = f->meta.value("wall_time_s", 0.0);
  if (const auto cpu = f->meta.find("cpu_time_s"); cpu != f->meta.end() && cpu->is_number()) p.cpu = cpu->get<double>();
  return p;
}

std::optional<Checkpoint> load_checkpoint(const std::string& partial, const GrowthRunOptions& opt, double density) {
  namespace fs = std::filesystem;
  if (!fs::exists(partial) || !fs::exists(partial + ".json")) return std::nullopt;
  try {
    return load_state(partial, opt, density, Source::checkpoint);
  } catch (const TornState& torn) {
    const std::string prev = io::previous_checkpoint(partial);
    if (!fs::exists(prev) || !fs::exists(prev + ".json")) throw;
    Checkpoint cp = load_state(prev, opt, density, Source::checkpoint);
    if (!opt.quiet)
      std::fprintf(stderr, "%s %s\n%s going on from the checkpoint before it, %s\n", opt.label.c_str(), torn.what(),
                   opt.label.c_str(), prev.c_str());
    return cp;
  }
}

namespace {

// The finished growth of this configuration at the output path, or nothing
// if what is there is not finished (or of another N); of another
// configuration, a ConfigError.
std::optional<Checkpoint> finished_state(const io::GrowthConfig& g, const GrowthRunOptions& opt) {
  namespace fs = std::filesystem;
  if (!fs::exists(g.output) || !fs::exists(g.output + ".json")) return std::nullopt;
  {
    std::ifstream in(g.output + ".json");
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.value("complete", false)) return std::nullopt;
  }
  Checkpoint cp = load_state(g.output, opt, g.engine.density, Source::finished);
  if (cp.state.projectiles_used != g.plan.C) return std::nullopt;
  return cp;
}

}  // namespace

std::optional<GrowthRunResult> load_finished(const io::GrowthConfig& g, const GrowthRunOptions& opt,
                                             bool keep_stages) {
  if (keep_stages && !std::filesystem::exists(g.output + ".stages.txt")) return std::nullopt;
  std::optional<Checkpoint> done = finished_state(g, opt);
  if (!done) return std::nullopt;
  GrowthRunResult res;
  res.state = std::move(done->state);
  if (keep_stages) res.stages = io::read_library_aggregate(g.output + ".stages.txt");
  res.finished_before = true;
  return res;
}

std::optional<GrowthRunResult> finished_after(const Checkpoint& cp, const std::string& stages_path,
                                              const io::GrowthConfig& g, const GrowthRunOptions& opt,
                                              bool keep_stages) {
  if (cp.state.projectiles_used + 1 != g.plan.C) return std::nullopt;
  std::optional<Checkpoint> done;
  try {
    done = finished_state(g, opt);
  } catch (const ConfigError&) {  // another configuration's: the checkpoint's run replaces it, as it would have
    return std::nullopt;
  }
  if (!done) return std::nullopt;
  const std::vector<CollisionRecord>& before = cp.state.records;
  const std::vector<CollisionRecord>& after = done->state.records;
  if (after.size() != before.size() + 1 || !std::equal(before.begin(), before.end(), after.begin()))
    return std::nullopt;  // not the growth that went on from this checkpoint
  GrowthRunResult res;
  if (keep_stages) {
    if (std::filesystem::exists(g.output + ".stages.txt")) {
      res.stages = io::read_library_aggregate(g.output + ".stages.txt");
    } else {  // not written (output.snapshots off, as in a library): the checkpoint's and the last one
      res.stages = checkpointed_stages(cp.path, stages_path, cp.state, false);
      res.stages.stages.push_back(stage_projectile(done->state.aggregate));
    }
  }
  res.state = std::move(done->state);
  res.finished_before = true;
  return res;
}

Checkpoint load_extension(const std::string& path, const GrowthRunOptions& opt, const GrowthPlan& plan,
                          double density) {
  if (!std::filesystem::exists(path)) throw ConfigError("--extend", "\"" + path + "\"", "no such file");
  Checkpoint cp = load_state(path, opt, density, Source::extension);
  if (cp.state.projectiles_used >= plan.C)
    throw ConfigError("--extend", "\"" + path + "\"",
                      "it has " + std::to_string(cp.state.aggregate.size()) + " spheres already; growth.N = " +
                          std::to_string(plan.N) + " must be larger to continue it");
  return cp;
}

LibraryAggregate checkpointed_stages(const std::string& from, const std::string& stages_path, const GrowthState& st,
                                     bool extension) {
  const std::string key = continuation_option(extension ? Source::extension : Source::checkpoint);
  if (extension)
    throw ConfigError(key, "\"" + from + "\"", "cannot extend a growth that keeps every stage; grow it again");
  if (!std::filesystem::exists(stages_path))
    throw ConfigError(key, "\"" + from + "\"",
                      "its stages (" + stages_path + ") are missing, so this run, which keeps every stage, cannot "
                      "continue it; remove it and start again");
  LibraryAggregate a = io::read_library_aggregate(stages_path);
  if (a.stages.size() < st.projectiles_used || a.stages.size() > st.projectiles_used + 1)
    throw ConfigError(key, "\"" + from + "\"",
                      "its stages (" + std::to_string(a.stages.size()) + " in " + stages_path + ") and state (" +
                          std::to_string(st.projectiles_used) +
                          " projectiles) disagree: it was torn by a crash; remove it and start again");
  a.stages.resize(st.projectiles_used);
  const Projectile& last = a.stages.back();
  if (last.pos != st.aggregate.pos)
    throw ConfigError(key, "\"" + from + "\"",
                      "its last stage in " + stages_path +
                          " is not its state: it was torn by a crash; remove it and start again");
  return a;
}

}  // namespace dustagg::cli
