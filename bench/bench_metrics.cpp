// Benchmarks of the structure metrics (issue 5): all metrics of an
// 1800-sphere aggregate, cross-section included, must take < 1 s on one core.
// Aggregates: a porous one from ballistic particle-cluster aggregation (fixed
// seed) and a compact one (12 x 12 x 12 simple-cubic block + 72 spheres on
// one face = 1800). Results: docs/benchmarks/metrics.md.
#include <benchmark/benchmark.h>

#include "metrics/aggregate_metrics.hpp"
#include "metrics/coordination.hpp"
#include "metrics/cross_section.hpp"
#include "metrics/fractal_dimension.hpp"
#include "metrics/test_shapes.hpp"

namespace {

using dustagg::test_shapes::Spheres;

const Spheres& porous() {
  static const Spheres s = dustagg::test_shapes::ballistic_aggregate(1800, 2024);
  return s;
}

const Spheres& compact() {
  static const Spheres s = [] {
    Spheres b = dustagg::test_shapes::cubic_block(12);
    for (int i = 0; b.x.size() < 1800; ++i) b.add({2.0 * (i % 12), 2.0 * (i / 12), 24.0});
    return b;
  }();
  return s;
}

const Spheres& pick(int which) { return which == 0 ? porous() : compact(); }

void BM_AllMetrics(benchmark::State& state) {
  const Spheres& s = pick(static_cast<int>(state.range(0)));
  dustagg::metrics::MetricsOptions opt;
  opt.cross_section_directions = static_cast<int>(state.range(1));
  double sink = 0.0;
  for (auto _ : state) {
    const auto m = dustagg::metrics::compute_metrics(s.x, s.r, opt);
    sink += m.P_gcs;
    benchmark::DoNotOptimize(sink);
  }
  state.SetLabel(state.range(0) == 0 ? "BPCA-1800" : "compact-1800");
}
BENCHMARK(BM_AllMetrics)->ArgsProduct({{0, 1}, {dustagg::metrics::kDefaultCrossSectionDirections}})
    ->Unit(benchmark::kMillisecond);

void BM_CrossSection(benchmark::State& state) {
  const Spheres& s = pick(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(dustagg::metrics::mean_projected_area(s.x, s.r, static_cast<int>(state.range(1))));
  state.SetLabel(state.range(0) == 0 ? "BPCA-1800" : "compact-1800");
}
BENCHMARK(BM_CrossSection)->ArgsProduct({{0, 1}, {100, 200, 400, 1000}})->Unit(benchmark::kMillisecond);

void BM_BoxCounting(benchmark::State& state) {
  const Spheres& s = pick(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    std::vector<std::string> w;
    benchmark::DoNotOptimize(dustagg::metrics::box_counting_dimension(s.x, s.r, w).dimension);
  }
  state.SetLabel(state.range(0) == 0 ? "BPCA-1800" : "compact-1800");
}
BENCHMARK(BM_BoxCounting)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_Coordination(benchmark::State& state) {
  const Spheres& s = pick(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(dustagg::metrics::mean_coordination(s.x, s.r));
  state.SetLabel(state.range(0) == 0 ? "BPCA-1800" : "compact-1800");
}
BENCHMARK(BM_Coordination)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
