// Per-collision cost of welded vs bound fragments (issue 4: "the per-collision
// cost with welded fragments is not higher than with bound ones").
// Grows the same aggregates (same library, same seeds: same projectiles,
// speeds and aims) once with bound and once with welded fragments and prints
// one row per collision (steps, simulated time, wall time, settled) and a
// summary per mode. Welded and bound runs of one seed are interleaved, so a
// busy machine slows both alike. Not part of the tests; run:
//   build/release/tools/bench_weld [N=30] [M=5] [seeds=2] [library_count=3]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "growth/grow.hpp"

using namespace dustagg;

namespace {

using Clock = std::chrono::steady_clock;

// As `dustagg library`: `count` aggregates grown one monomer at a time, every stage kept.
FragmentLibrary make_library(std::size_t count, std::uint32_t size, std::uint64_t seed) {
  FragmentLibrary lib;
  lib.source = "<bench_weld in-memory library>";
  for (std::size_t k = 0; k < count; ++k) {
    GrowthPlan plan = make_plan(size, 1, std::nullopt);
    plan.seed = seed + k;
    LibraryAggregate agg;
    GrowthCallbacks cb;
    cb.on_stage = [&](const GrowthState& st) {
      Projectile p;
      p.pos = st.aggregate.pos;
      p.vel = st.aggregate.vel;
      p.omega = st.aggregate.omega;
      p.radius = st.aggregate.radius;
      agg.stages.push_back(std::move(p));
    };
    grow(plan, EngineConfig{}, CollisionSettings{}, cb);
    lib.aggregates.push_back(std::move(agg));
  }
  return lib;
}

struct Row {
  std::uint32_t index;
  std::uint64_t steps;
  double sim_time, wall, speed;
  bool settled;
  std::uint32_t retries;
};

std::vector<Row> run(const GrowthPlan& plan) {
  std::vector<Row> rows;
  auto t0 = Clock::now();
  GrowthCallbacks cb;
  cb.on_stage = [&](const GrowthState& st) {
    const auto t1 = Clock::now();
    if (!st.records.empty()) {
      const CollisionRecord& r = st.records.back();
      rows.push_back({r.index, r.steps, r.simulated_time, std::chrono::duration<double>(t1 - t0).count(), r.speed,
                      r.settled, r.retries});
    }
    t0 = t1;
  };
  grow(plan, EngineConfig{}, CollisionSettings{}, cb);
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  const std::uint32_t n = argc > 1 ? static_cast<std::uint32_t>(std::atoi(argv[1])) : 30;
  const std::uint32_t m = argc > 2 ? static_cast<std::uint32_t>(std::atoi(argv[2])) : 5;
  const int seeds = argc > 3 ? std::atoi(argv[3]) : 2;
  const std::size_t lib_count = argc > 4 ? static_cast<std::size_t>(std::atoi(argv[4])) : 3;
  const auto tl = Clock::now();
  const FragmentLibrary lib = make_library(lib_count, m, 1000);
  std::printf("library: %zu aggregates of %u monomers, %.1f s\n", lib_count, m,
              std::chrono::duration<double>(Clock::now() - tl).count());
  std::printf("N = %u, M = %u, 1000 K, default engine and settle criterion\n\n", n, m);
  std::printf("%-7s %4s %4s %8s %10s %11s %9s %10s %7s %3s\n", "mode", "seed", "coll", "speed", "steps",
              "sim_t[s]", "wall[s]", "us/step", "settled", "ret");
  struct Sum {
    double wall = 0, steps = 0, sim = 0;
    int coll = 0, settled = 0;
  } sum[2];
  for (int seed = 1; seed <= seeds; ++seed) {
    for (const bool weld : {false, true}) {
      GrowthPlan plan = make_plan(n, m, std::nullopt);
      plan.seed = static_cast<std::uint64_t>(seed);
      plan.library = &lib;
      plan.weld = weld;
      for (const Row& r : run(plan)) {
        std::printf("%-7s %4d %4u %8.3f %10llu %11.3e %9.3f %10.3f %7s %3u\n", weld ? "welded" : "bound", seed,
                    r.index, r.speed, static_cast<unsigned long long>(r.steps), r.sim_time, r.wall,
                    1e6 * r.wall / static_cast<double>(r.steps), r.settled ? "yes" : "no", r.retries);
        Sum& s = sum[weld];
        s.wall += r.wall;
        s.steps += static_cast<double>(r.steps);
        s.sim += r.sim_time;
        ++s.coll;
        s.settled += r.settled;
      }
    }
  }
  std::printf("\n%-7s %6s %14s %14s %14s %10s %8s\n", "mode", "colls", "steps/coll", "sim_t/coll[s]",
              "wall/coll[s]", "us/step", "settled");
  for (const bool weld : {false, true}) {
    const Sum& s = sum[weld];
    std::printf("%-7s %6d %14.0f %14.3e %14.3f %10.3f %5d/%d\n", weld ? "welded" : "bound", s.coll, s.steps / s.coll,
                s.sim / s.coll, s.wall / s.coll, 1e6 * s.wall / s.steps, s.settled, s.coll);
  }
  return 0;
}
