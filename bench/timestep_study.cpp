// Per-collision convergence in the time-step factor c (issue 3, study c).
//
// Grows aggregates (by monomers, or by fragments from a library) with the configured settings (default c and
// the settle criterion), and before every collision runs the same collision
// (same state, same random stream: same speed, aim and start) also with c/2
// and with 3c. The end states are compared with the configured-c result:
//   - the largest sphere displacement after removing the best-fit rigid
//     motion (Kabsch), in units of r0;
//   - contacts (d < connect_factor (ri + rj)) in one end state and not in the other.
// c/2 vs c says whether the configured c is converged collision by
// collision; 3c vs c whether a three times larger c would be. Growth goes on
// from the configured-c result. One Markdown row per collision on stdout,
// then a summary.
//
//   build/release/bench/timestep_study [CONFIG] --seeds 10 [--first-seed 1] [--set key=value ...]
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "growth/collision.hpp"
#include "growth/grow.hpp"
#include "growth/rigid_motion.hpp"
#include "io/library_file.hpp"
#include "io/read_growth_config.hpp"
#include "contact_sets.hpp"
#include "study_setup.hpp"

using namespace dustagg;

namespace {

// Pairs in contact (d < factor (ri + rj)) in one end state and not in the other.
std::size_t contacts_differing(const SphereStore& a, const SphereStore& b, double factor) {
  const bench::ContactChange ch =
      bench::contact_change(bench::contact_set(a.pos, a.radius, factor), bench::contact_set(b.pos, a.radius, factor));
  return ch.made + ch.broken;
}

struct Tally {
  std::size_t n = 0, over_1e2 = 0, over_1e1 = 0, contact_changed = 0;
  void add(double disp, std::size_t changed) {
    ++n;
    over_1e2 += disp > 1e-2;
    over_1e1 += disp > 1e-1;
    contact_changed += changed > 0;
  }
  void print(const char* what) const {
    std::printf("| %s | %zu | %zu (%.3f) | %zu (%.3f) | %zu (%.3f) |\n", what, n, over_1e2, double(over_1e2) / n,
                over_1e1, double(over_1e1) / n, contact_changed, double(contact_changed) / n);
  }
};

}  // namespace

int main(int argc, char** argv) try {
  bench::CommonArgs a;
  for (int i = 1; i < argc; ++i) {
    if (!bench::parse_common(a, argc, argv, i))
      throw ConfigError("argument", argv[i], "[CONFIG] --seeds S, --first-seed F, --set key=value");
  }
  if (a.settle_until != 0 || !a.out.empty()) throw ConfigError("argument", "--settle-until / --out", "not used by this study");
  std::printf("| seed | collision | N after | speed [cm/s] | disp c/2 vs c [r0] | contacts differing c/2 vs c | "
              "disp 3c vs c [r0] | contacts differing 3c vs c |\n|---|---|---|---|---|---|---|---|\n");
  Tally half, triple;
  double c_used = 0.0;
  bench::for_each_collision(a, "time-step study", [&](const bench::StudySetup& su, int seed, const GrowthState& st,
                                                      std::uint32_t p, const Projectile& proj) {
    const io::GrowthConfig& g = su.g;
    c_used = g.engine.c;
    EngineConfig e_half = g.engine, e_triple = g.engine;
    e_half.c *= 0.5;
    e_triple.c *= 3.0;
    if (e_triple.c > 0.2) throw ConfigError("engine.c", std::to_string(g.engine.c), "3c must stay <= 0.2");
    const double factor = g.collision.connect_factor;
    SphereStore a = st.aggregate, b = st.aggregate, c = st.aggregate;
    const CollisionRecord ra = collide(a, proj, g.engine, g.collision, su.plan.seed, p, {}, su.plan.weld);
    collide(b, proj, e_half, g.collision, su.plan.seed, p, {}, su.plan.weld);
    collide(c, proj, e_triple, g.collision, su.plan.seed, p, {}, su.plan.weld);
    const double dh = non_rigid_displacement(a.pos, b.pos) / g.plan.radii.r0;
    const double dt = non_rigid_displacement(a.pos, c.pos) / g.plan.radii.r0;
    const std::size_t ch = contacts_differing(a, b, factor), ct = contacts_differing(a, c, factor);
    half.add(dh, ch);
    triple.add(dt, ct);
    std::printf("| %d | %u | %zu | %.3g | %.2e | %zu | %.2e | %zu |\n", seed, p, a.size(), ra.speed, dh, ch, dt, ct);
    std::fflush(stdout);
  });
  std::printf("\nSummary (c = %g): collisions whose end state differs from the c result\n\n", c_used);
  std::printf("| comparison | collisions | displacement > 0.01 r0 | > 0.1 r0 | contact set differs |\n|---|---|---|---|---|\n");
  half.print("c/2 vs c");
  triple.print("3c vs c");
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "timestep_study: %s\n", e.what());
  return 1;
}
