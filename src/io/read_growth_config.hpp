#pragma once
// Reads a growth run's configuration: the engine tables (read_engine_config.hpp)
// plus
//   [growth]    N, M, C (exactly one may be left out; N = C M), T [K] = 1000,
//               seed = 1, mode = "collisions" | "sticking", library = "" (a
//               directory made by `dustagg library`; needed when M > 1),
//               weld = false (true: each fragment, M > 1, one rigid body; monomers stay free)
//   [monomer]   distribution = "lognormal" | "constant", r0 [cm] = 1e-5, sigma = 0.2
//   [collision] duration = "settle" | "fixed", max_time [s] = 5e-4,
//               settle_window [s] = 2e-6, settle_energy = 1e-6, near_gap = 0.01, check_every = 200,
//               initial_gap [cm] (default: the smallest monomer radius),
//               max_retries = 10, connect_factor = 1.01
//   [output]    path = "aggregate.txt", snapshots = false (every stage, library format,
//               to PATH.stages.txt)
#include <string>

#include "growth/grow.hpp"
#include "io/config.hpp"

namespace dustagg::io {

struct GrowthConfig {
  GrowthPlan plan;
  EngineConfig engine;
  CollisionSettings collision;
  std::string library_dir;
  std::string output = "aggregate.txt";
  bool snapshots = false;
};

GrowthConfig read_growth_config(Config& cfg);

}  // namespace dustagg::io
