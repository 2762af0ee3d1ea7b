#pragma once
// The configuration set-up the growth studies share (settle_study,
// settle_criteria, timestep_study): a config file (optional) plus --set
// overrides plus the seed, read as `dustagg grow` reads it, unknown keys
// rejected, growth by collisions required, and the fragment library loaded
// when the plan needs one.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/config.hpp"
#include "core/error.hpp"
#include "growth/fragment_library.hpp"
#include "growth/grow.hpp"
#include "io/library_file.hpp"
#include "io/read_growth_config.hpp"

namespace dustagg::bench {

struct StudySetup {
  Config cfg;
  io::GrowthConfig g;
  GrowthPlan plan;                        // plan.library points into `library`
  std::optional<FragmentLibrary> library;
};

// `extra` are applied after `sets` and the seed (the study's own settings).
// Heap-allocated: plan.library points into the object.
inline std::unique_ptr<StudySetup> setup_study(const std::string& config_file, const std::vector<std::string>& sets,
                                               int seed, const std::vector<std::string>& extra,
                                               const std::string& study) {
  auto s = std::make_unique<StudySetup>();
  s->cfg = config_file.empty() ? Config{} : Config::from_file(config_file);
  for (const auto& v : sets) s->cfg.set(v);
  s->cfg.set("growth.seed=" + std::to_string(seed));
  for (const auto& v : extra) s->cfg.set(v);
  s->g = io::read_growth_config(s->cfg);
  s->cfg.reject_unknown();
  if (s->g.plan.mode != GrowthMode::collisions)
    throw ConfigError("growth.mode", to_string(s->g.plan.mode), "the " + study + " grows by collisions");
  s->plan = s->g.plan;
  s->library = io::library_for(s->plan, s->g.library_dir, s->g.engine.density);
  if (s->library) s->plan.library = &*s->library;
  return s;
}

}  // namespace dustagg::bench
