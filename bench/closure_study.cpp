// Late contact closures: real dynamics or an artefact of the time step? (issue 3)
//
// The settle criterion needs its near-contact check because pairs keep
// closing long after the kinetic energy has gone (up to ~4e-4 s after
// contact, results/validation/README.md). The sliding friction of the paper
// model is kinetic only: at rest it chatters about v_t = 0 with a step of
// mu_s F_el dt / m, which can drive a creep whose rate scales with dt. If the
// late closures are such creep, halving the time step delays them (their
// time doubles) or leaves them unmade within max_time; if they are real
// dynamics, their times agree.
//
// Grows aggregates with the configured settings (default: settle criterion,
// c as configured) and before every collision runs the same collision (same
// state, same random stream: same speed, aim and start) for the fixed
// duration at c x each factor of --factors (default 1 and 0.5). For each it
// records t_last, the time of the last change of the set of touching pairs
// (d < ri + rj), and the touching pairs at the end. One Markdown row per
// collision on stdout, then a summary of the collisions whose t_last is
// late (> 1e-5 s at c) in either run. Each row also gives, per run, the
// touching pairs at 1e-5, 1.25e-4 and 2.5e-4 s: a creep whose rate scales
// with dt makes the c/2 run at time t look like the c run at t/2, real
// dynamics make them alike at the same t (scripts/closure_summary.py tests
// both).
//
// --settle-until N0: compare only the collisions onto aggregates of at least
// N0 spheres (growth up to there, and between the compared collisions, goes
// on with the configured criterion; `--set collision.near_gap=0` makes the
// way to N0 cheap).
//
//   build/release/bench/closure_study [CONFIG] --seeds S [--first-seed F] [--factors 1,0.5]
//       [--settle-until N0] [--set key=value ...]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "factors.hpp"
#include "growth/collision.hpp"
#include "growth/grow.hpp"
#include "growth/rigid_motion.hpp"
#include "study_setup.hpp"

using namespace dustagg;

namespace {

// The times at which the touching pairs are also counted [s].
constexpr double kProbeTimes[] = {1e-5, 1.25e-4, 2.5e-4};
constexpr std::size_t kProbes = std::size(kProbeTimes);
static_assert(kProbes == 3, "the table's header and rows name three probe times (1e-5/1.25e-4/2.5e-4 s)");

struct Closure {
  double t_last = 0.0;           // last change of the touching set [s]
  std::uint32_t touching = 0;    // touching pairs at the end
  std::uint32_t touching_at[kProbes] = {};  // at the first check at or after kProbeTimes[k]
  double speed = 0.0;            // [cm/s]
  SphereStore end;
};

Closure run_fixed(const SphereStore& start, const Projectile& proj, const EngineConfig& e, CollisionSettings cs,
                  const GrowthPlan& plan, std::uint32_t p) {
  cs.fixed_duration = true;
  Closure c;
  c.end = start;
  std::uint64_t last_sig = 0;
  std::uint32_t attempt = ~0u;
  const CollisionProgress watch = [&](const CollisionCheck& k) {
    if (k.attempt != attempt) {  // a retry starts over
      attempt = k.attempt;
      last_sig = k.start_signature;
      c.t_last = 0.0;
      for (std::uint32_t& n : c.touching_at) n = ~0u;
    }
    for (std::size_t q = 0; q < kProbes; ++q)
      if (c.touching_at[q] == ~0u && k.time >= kProbeTimes[q]) c.touching_at[q] = k.contacts;
    if (k.signature != last_sig) {
      last_sig = k.signature;
      c.t_last = k.time;
    }
  };
  const CollisionRecord r = collide(c.end, proj, e, cs, plan.seed, p, watch, plan.weld);
  c.touching = r.contacts;
  c.speed = r.speed;
  for (std::uint32_t& n : c.touching_at)
    if (n == ~0u) n = c.touching;  // a run shorter than the probe time
  return c;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) try {
  bench::CommonArgs a;
  std::vector<double> factors = {1.0, 0.5};
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (bench::parse_common(a, argc, argv, i)) continue;
    if (s == "--factors" && i + 1 < argc) factors = bench::parse_factors(argv[++i], 2);
    else throw ConfigError("argument", s, "[CONFIG] --seeds S, --first-seed F, --factors F1,F2,..., --settle-until N0, --set key=value");
  }
  if (a.seeds < 1) throw ConfigError("--seeds", std::to_string(a.seeds), "must be >= 1");
  if (!a.out.empty()) throw ConfigError("argument", "--out", "not used by this study (the table goes to stdout)");
  // compares only collisions onto aggregates of at least N0 spheres: N0 must leave some
  bench::check_settle_until(bench::setup_study(a.config_file, a.sets, a.first_seed, {}, "closure study")->plan,
                            a.settle_until);
  std::printf("| seed | collision | N after | speed [cm/s] |");
  for (double f : factors) std::printf(" t_last %gc [s] | touching %gc |", f, f);
  for (std::size_t k = 1; k < factors.size(); ++k) std::printf(" disp %gc vs %gc [r0] |", factors[k], factors[0]);
  for (double f : factors) std::printf(" touching %gc at 1e-5/1.25e-4/2.5e-4 s |", f);
  std::printf("\n|---|---|---|---|");
  for (std::size_t k = 0; k < 4 * factors.size() - 1; ++k) std::printf("---|");
  std::printf("\n");
  const double late = 1e-5;
  std::vector<std::size_t> late_count(factors.size(), 0);
  std::vector<std::vector<double>> ratio(factors.size());  // t_last(f) / t_last(ref) over late collisions
  std::vector<std::size_t> touching_diff(factors.size(), 0);
  std::size_t collisions = 0, late_any = 0;
  double c_used = 0.0;
  bench::for_each_collision(a, "closure study", [&](const bench::StudySetup& su, int seed, const GrowthState& st,
                                                    std::uint32_t p, const Projectile& proj) {
    if (st.aggregate.size() < a.settle_until) return;
    const io::GrowthConfig& g = su.g;
    c_used = g.engine.c;
    std::vector<Closure> runs;
    for (double f : factors) {
      EngineConfig e = g.engine;
      e.c *= f;
      runs.push_back(run_fixed(st.aggregate, proj, e, g.collision, su.plan, p));
    }
    ++collisions;
    bool any = false;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      late_count[k] += runs[k].t_last > late;
      any |= runs[k].t_last > late;
      touching_diff[k] += runs[k].touching != runs[0].touching;
    }
    if (any) {
      ++late_any;
      for (std::size_t k = 1; k < runs.size(); ++k)
        ratio[k].push_back(runs[k].t_last / std::max(runs[0].t_last, 1e-12));
    }
    std::printf("| %d | %u | %zu | %.3g |", seed, p, runs[0].end.size(), runs[0].speed);
    for (const Closure& c : runs) std::printf(" %.3e | %u |", c.t_last, c.touching);
    for (std::size_t k = 1; k < runs.size(); ++k)
      std::printf(" %.2e |", non_rigid_displacement(runs[0].end.pos, runs[k].end.pos) / g.plan.radii.r0);
    for (const Closure& c : runs) std::printf(" %u/%u/%u |", c.touching_at[0], c.touching_at[1], c.touching_at[2]);
    std::printf("\n");
    std::fflush(stdout);
  });
  std::printf("\nSummary (c = %g, %zu collisions; late: t_last > %g s in any run: %zu)\n\n", c_used, collisions, late,
              late_any);
  std::printf("| run | late collisions | touching pairs at the end differ from %gc | median t_last / t_last(%gc) over the late ones |\n|---|---|---|---|\n",
              factors[0], factors[0]);
  for (std::size_t k = 0; k < factors.size(); ++k)
    std::printf("| %gc | %zu | %zu | %s |\n", factors[k], late_count[k], touching_diff[k],
                k == 0 ? "1" : ratio[k].empty() ? "-" : std::to_string(median(ratio[k])).c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "closure_study: %s\n", e.what());
  return 1;
}
