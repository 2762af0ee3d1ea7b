// Engine speed: particle-steps per second of one force + integrate step on
// compact and porous aggregates of N = 30, 300 and 1800 spheres, single
// thread, default configuration (cutoff Verlet list) and the exact all-pairs
// reference. Run (not part of the tests):
//   build/release/bench/bench_engine --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "experiments/test_aggregates.hpp"
#include "integrator/engine.hpp"
#include "integrator/engine_config.hpp"

using namespace dustagg;

namespace {

SphereStore make(int kind, std::size_t n) {
  if (kind == 0) return compact_fcc_aggregate(n, 1e-5, 2.25);
  return porous_ballistic_aggregate(n, MonomerRadii{}, 2.25, 1);
}

void engine_steps(benchmark::State& state, int kind, bool exact) {
  const auto n = static_cast<std::size_t>(state.range(0));
  SphereStore s = make(kind, n);
  // give every sphere a small thermal-like velocity so that contacts load and unload
  Rng rng({7});
  for (auto& v : s.vel) v = {rng.normal() * 0.1, rng.normal() * 0.1, rng.normal() * 0.1};
  EngineConfig cfg;
  cfg.exact_pairs = exact;
  Engine e(s, resolve(cfg, s, 6.1));
  const std::uint64_t chunk = 100;
  for (auto _ : state) e.run(chunk);
  const double ps = static_cast<double>(state.iterations() * chunk * n);
  state.counters["particle_steps_per_s"] = benchmark::Counter(ps, benchmark::Counter::kIsRate);
  state.counters["ns_per_particle_step"] =
      benchmark::Counter(ps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["N"] = static_cast<double>(n);
  state.counters["contacts"] = e.contacts();
  state.counters["far_refresh_per_step"] =
      static_cast<double>(e.far_refreshes()) / static_cast<double>(state.iterations() * chunk);
}

}  // namespace

BENCHMARK_CAPTURE(engine_steps, compact_cutoff, 0, false)->Arg(30)->Arg(300)->Arg(1800)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(engine_steps, porous_cutoff, 1, false)->Arg(30)->Arg(300)->Arg(1800)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(engine_steps, compact_exact, 0, true)->Arg(30)->Arg(300)->Arg(1800)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(engine_steps, porous_exact, 1, true)->Arg(30)->Arg(300)->Arg(1800)->Unit(benchmark::kMillisecond);
