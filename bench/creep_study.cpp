// Creep of a calm aggregate: does it scale with the time step? (issue 3, study d)
//
// The late contact closures that the settle criterion's near-contact check
// waits for happen after the kinetic energy has gone. If they are a creep
// driven by the discretisation (the kinetic-only sliding and rolling friction
// flip sign every step at rest, with a velocity step of mu F_el dt / m; the
// k_in / k_out switch of the normal force follows the sign of each step's
// change of d), their rate is proportional to dt, and a run at c x f at time
// t looks like the reference run at time f t. This study isolates that: it
// reads an aggregate (a dustagg file, e.g. the end state of a collision),
// sets every velocity and spin to zero (unless --keep-velocities), and runs
// it with nothing else happening, at c x each factor, with k_in from the
// stiffness rule at --speed (that of the collision that made it).
// Per factor and time (T/8, T/4, T/2, T): touching pairs (d < ri + rj), how
// many were made and broken since the start, the largest non-rigid
// displacement since the start [r0], the mean overlap of the touching pairs
// [r0] and the internal kinetic energy of the centres.
//
//   build/release/bench/creep_study AGGREGATE --speed V [--time T] [--factors 1,0.5,2]
//       [--keep-velocities] [--set key=value ...]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "contact_sets.hpp"
#include "core/error.hpp"
#include "factors.hpp"
#include "positive_number.hpp"
#include "growth/rigid_motion.hpp"
#include "integrator/engine.hpp"
#include "integrator/engine_config.hpp"
#include "io/aggregate_file.hpp"
#include "io/config.hpp"
#include "io/read_engine_config.hpp"

using namespace dustagg;

namespace {

double mean_overlap(const SphereStore& s, const bench::ContactSet& touching) {
  if (touching.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& [i, j] : touching) sum += s.radius[i] + s.radius[j] - norm(s.pos[j] - s.pos[i]);
  return sum / static_cast<double>(touching.size());
}

}  // namespace

int main(int argc, char** argv) try {
  std::string file;
  double speed = 0.0, duration = 2e-4;
  std::vector<double> factors = {1.0, 0.5, 2.0};
  bool keep_velocities = false;
  Config cfg;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw ConfigError(s, "(nothing)", "needs a value");
      return argv[++i];
    };
    if (s == "--speed") speed = bench::parse_positive("--speed", value());
    else if (s == "--time") duration = bench::parse_positive("--time", value());
    else if (s == "--factors") factors = bench::parse_factors(value(), 1);
    else if (s == "--keep-velocities") keep_velocities = true;
    else if (s == "--set") cfg.set(value());
    else if (!s.empty() && s[0] != '-' && file.empty()) file = s;
    else throw ConfigError("argument", s, "AGGREGATE --speed V [--time T] [--factors F1,F2,...] [--keep-velocities] [--set key=value]");
  }
  if (file.empty()) throw ConfigError("AGGREGATE", "(missing)", "a dustagg aggregate file");
  if (!(speed > 0.0)) throw ConfigError("--speed", "(missing)", "the collision speed that sets k_in [cm/s]");
  const EngineConfig engine = read_engine_config(cfg);
  cfg.reject_unknown();
  SphereStore start = io::read_aggregate_state(file, engine.density);
  if (!keep_velocities)
    for (std::size_t i = 0; i < start.size(); ++i) start.vel[i] = start.omega[i] = Vec3{};
  const double r0 = reference_radius(start);
  const bench::ContactSet touching0 = bench::contact_set(start.pos, start.radius, 1.0);
  std::printf("Creep study: %s, N = %zu, speed %g cm/s, %s, T = %g s, touching pairs at the start %zu\n\n",
              file.c_str(), start.size(), speed, keep_velocities ? "velocities kept" : "at rest", duration,
              touching0.size());
  std::printf("| factor | dt [s] | t [s] | steps | touching | made | broken | displacement [r0] | mean overlap [r0] | "
              "internal KE [erg] |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (double f : factors) {
    EngineConfig e = engine;
    e.c *= f;
    SphereStore s = start;
    const EngineSettings es = resolve(e, s, speed);
    Engine en(s, es);
    std::uint64_t done = 0;
    for (double frac : {0.125, 0.25, 0.5, 1.0}) {
      const auto target = static_cast<std::uint64_t>(std::llround(frac * duration / es.dt));
      if (target > done) en.run(target - done);
      done = target;
      const SphereStore& now = en.spheres();
      const bench::ContactSet touching = bench::contact_set(now.pos, now.radius, 1.0);
      const bench::ContactChange ch = bench::contact_change(touching0, touching);
      std::printf("| %g | %.3e | %.3e | %llu | %zu | %zu | %zu | %.3e | %.3e | %.2e |\n", f, es.dt, en.time(),
                  static_cast<unsigned long long>(en.steps()), touching.size(), ch.made, ch.broken,
                  non_rigid_displacement(start.pos, now.pos) / r0, mean_overlap(now, touching) / r0,
                  rigid_motion(now).kinetic_internal_centres);
      std::fflush(stdout);
    }
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "creep_study: %s\n", e.what());
  return 1;
}
