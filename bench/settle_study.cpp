// Validation of the settle criterion (issue 3, study a): for collisions of
// monomer growth runs at 1000 K, the same collision is run twice from the
// same state and random stream: once stopped by the settle criterion, once
// for the full fixed duration (5e-4 s). Both trajectories are identical up to
// the settle point, so the difference of their end states is exactly how
// much the structure still changed after the criterion stopped:
//   - the largest sphere displacement after removing the best-fit rigid motion
//     (Kabsch), in units of r0;
//   - contacts (d < 1.01 (ri + rj)) made or broken.
// Writes one Markdown row per collision to stdout.
//
//   build/release/bench/settle_study [max_N] [seeds] [first_seed] [c]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <utility>

#include "growth/collision.hpp"
#include "growth/grow.hpp"
#include "growth/rigid_motion.hpp"

using namespace dustagg;

namespace {
std::set<std::pair<std::size_t, std::size_t>> contact_set(const SphereStore& s, double factor) {
  std::set<std::pair<std::size_t, std::size_t>> c;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const double lim = factor * (s.radius[i] + s.radius[j]);
      if (norm2(s.pos[j] - s.pos[i]) < lim * lim) c.insert({i, j});
    }
  return c;
}
}  // namespace

int main(int argc, char** argv) {
  const std::uint32_t max_n = argc > 1 ? static_cast<std::uint32_t>(std::atoi(argv[1])) : 12;
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 1;
  const int first_seed = argc > 3 ? std::atoi(argv[3]) : 1;
  EngineConfig engine;
  if (argc > 4) engine.c = std::atof(argv[4]);
  CollisionSettings settle;
  CollisionSettings fixed = settle;
  fixed.fixed_duration = true;
  std::printf("| seed | collision | N after | speed [cm/s] | t_settle [s] | steps settle | steps fixed | max non-rigid displacement [r0] | contacts made | contacts broken |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
    GrowthPlan plan = make_plan(max_n, 1, std::nullopt);
    plan.seed = static_cast<std::uint64_t>(seed);
    // the settle-criterion growth, stage by stage
    GrowthState st;
    const Projectile first = draw_projectile(plan, 0);
    st.aggregate.add(first.pos[0], first.radius[0], engine.density);
    for (std::uint32_t p = 1; p < plan.C; ++p) {
      const Projectile proj = draw_projectile(plan, p);
      SphereStore a = st.aggregate, b = st.aggregate;
      const CollisionRecord ra = collide(a, proj, engine, settle, plan.seed, p);
      const CollisionRecord rb = collide(b, proj, engine, fixed, plan.seed, p);
      const double disp = non_rigid_displacement(a.pos, b.pos) / plan.radii.r0;
      const auto ca = contact_set(a, settle.connect_factor), cb = contact_set(b, settle.connect_factor);
      std::size_t made = 0, broken = 0;
      for (const auto& c : cb) made += ca.count(c) == 0;
      for (const auto& c : ca) broken += cb.count(c) == 0;
      std::printf("| %d | %u | %zu | %.3g | %.3g | %llu | %llu | %.2e | %zu | %zu |\n", seed, p, a.size(), ra.speed,
                  ra.simulated_time, static_cast<unsigned long long>(ra.steps),
                  static_cast<unsigned long long>(rb.steps), disp, made, broken);
      std::fflush(stdout);
      st.aggregate = a;  // continue the growth with the settle-criterion result
    }
  }
  return 0;
}
