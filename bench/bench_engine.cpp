// Engine speed: particle-steps per second of one force + integrate step on
// compact and porous aggregates of N = 30, 300 and 1800 spheres, single
// thread, default configuration (cutoff Verlet list) and the exact all-pairs
// reference; and on the three aggregates grown by collisions to N = 100 of
// the growth benchmark (results/growth_benchmark_runs; grown/1-3: seeds
// 1-3), what growth runs on; and on seed 2's N = 257 state of the N = 300
// growth with its own velocities (a collision's late, creeping motion), at
// the far-force hold's default gap and others (what the hold buys and what
// a smaller near gap would). Run (not part of the tests):
//   build/release/bench/bench_engine --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <string>

#include "experiments/test_aggregates.hpp"
#include "io/aggregate_file.hpp"
#include "integrator/engine.hpp"
#include "integrator/engine_config.hpp"

using namespace dustagg;

namespace {

// kind 0: compact, 1: porous (n spheres); 2: grown, seed n's N = 100 aggregate
SphereStore make(int kind, std::size_t n) {
  if (kind == 0) return compact_fcc_aggregate(n, 1e-5, 2.25);
  if (kind == 1) return porous_ballistic_aggregate(n, MonomerRadii{}, 2.25, 1);
  const std::string runs = std::string(DUSTAGG_SOURCE_DIR) + "/results/growth_benchmark_runs/";
  const std::string seed = std::to_string(n);
  return io::read_aggregate_state(
      runs + (n == 3 ? "kinetic_N100/N100_seed3.txt" : "partial/kinetic/N100_seed" + seed + ".txt"), 2.25);
}

// Runs the engine in chunks of 100 steps for as long as the benchmark asks, and reports its counters.
void time_steps(benchmark::State& state, SphereStore& s, const EngineConfig& cfg) {
  const std::size_t n = s.size();
  Engine e(s, resolve(cfg, s, 6.1));
  const double contacts = e.contacts();  // the starting state's (the constructor evaluates its forces)
  const std::uint64_t chunk = 100;
  for (auto _ : state) e.run(chunk);
  const double ps = static_cast<double>(state.iterations() * chunk * n);
  state.counters["particle_steps_per_s"] = benchmark::Counter(ps, benchmark::Counter::kIsRate);
  state.counters["ns_per_particle_step"] =
      benchmark::Counter(ps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["N"] = static_cast<double>(n);
  state.counters["contacts"] = contacts;  // not the last chunk's: that would depend on the iteration count
  state.counters["far_refresh_per_step"] =
      static_cast<double>(e.far_refreshes()) / static_cast<double>(state.iterations() * chunk);
}

void engine_steps(benchmark::State& state, int kind, bool exact) {
  SphereStore s = make(kind, static_cast<std::size_t>(state.range(0)));
  // give every sphere a small thermal-like velocity so that contacts load and unload
  Rng rng({7});
  for (auto& v : s.vel) v = {rng.normal() * 0.1, rng.normal() * 0.1, rng.normal() * 0.1};
  EngineConfig cfg;
  cfg.exact_pairs = exact;
  time_steps(state, s, cfg);
}

// Seed 2's N = 257 checkpoint (results/growth_benchmark_runs/engine_states),
// its own velocities and spins, engine.far_gap = range / 100 r_ref (150: the
// default; 900, the cutoff gap: no hold).
void grown_257(benchmark::State& state) {
  SphereStore s = io::read_aggregate_state(
      std::string(DUSTAGG_SOURCE_DIR) + "/results/growth_benchmark_runs/engine_states/N257_seed2.txt", 2.25);
  EngineConfig cfg;
  cfg.far_gap = static_cast<double>(state.range(0)) / 100.0;
  time_steps(state, s, cfg);
}

}  // namespace

BENCHMARK_CAPTURE(engine_steps, compact_cutoff, 0, false)->Arg(30)->Arg(300)->Arg(1800)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(engine_steps, porous_cutoff, 1, false)->Arg(30)->Arg(300)->Arg(1800)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(engine_steps, compact_exact, 0, true)->Arg(30)->Arg(300)->Arg(1800)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(engine_steps, porous_exact, 1, true)->Arg(30)->Arg(300)->Arg(1800)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(engine_steps, grown_cutoff, 2, false)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);
// named engine_steps/... as the others, so that scripts/engine_ab.py reads it too
const auto* const grown_257_far_gaps = benchmark::RegisterBenchmark("engine_steps/grown257_far_gap", grown_257)
                                           ->Arg(150)->Arg(100)->Arg(50)->Arg(25)->Arg(900)
                                           ->Unit(benchmark::kMillisecond);
