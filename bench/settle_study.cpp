// Validation of the settle criterion (issue 3, studies a and b).
//
// Grows aggregates exactly as `dustagg grow --set collision.duration=fixed`
// does (same configuration keys, same random streams), and before every
// collision runs the same collision a second time, from the same state and
// random stream, stopped by the settle criterion. Both trajectories are
// identical up to the settle point, so the difference of their end states is
// exactly how much the structure still changed after the criterion stopped
// (study a):
//   - the largest sphere displacement after removing the best-fit rigid motion
//     (Kabsch), in units of r0;
//   - contacts (d < connect_factor (ri + rj)) made or broken.
// The grown fixed-duration aggregates are written as the project's aggregate
// files (OUT/fixed_N<N>_M<M>_seedNNN.txt + .json, with metrics), so that their ensemble
// can be compared with settle-criterion growth (study b,
// scripts/ensemble_compare.py). A seed whose files exist is not run again
// (its table rows are kept in OUT/rows_<name>.md): an interrupted study resumes.
//
//   build/release/bench/settle_study --out DIR --seeds 30 [--first-seed 1]
//       [--settle-until N0] [--set key=value ...] [CONFIG.toml]
// --settle-until N0 grows the first N0 monomers by the settle criterion alone
// and compares only the collisions after it (samples of large aggregates at
// the cost of a few fixed-duration collisions; files OUT/fromN0_N<N>_M<M>_seedNNN.*).
// prints one Markdown row per collision to stdout.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "growth/collision.hpp"
#include "growth/grow.hpp"
#include "growth/rigid_motion.hpp"
#include "io/aggregate_file.hpp"
#include "io/atomic_file.hpp"
#include "io/growth_records.hpp"
#include "io/json_util.hpp"
#include "io/library_file.hpp"
#include "io/read_growth_config.hpp"
#include "contact_sets.hpp"
#include "study_setup.hpp"

using namespace dustagg;

namespace {

using Args = bench::CommonArgs;

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i)
    if (!bench::parse_common(a, argc, argv, i))
      throw ConfigError("argument", argv[i], "--out DIR, --seeds S, --first-seed F, --settle-until N0, --set key=value, CONFIG.toml");
  bench::check_common(a);
  return a;
}

// One seed: the table rows, and the fixed-duration aggregate written to `path`.
std::string run_seed(const Args& args, int seed, const std::string& path) {
  const auto su = bench::setup_study(args.config_file, args.sets, seed,
                                     {"collision.duration=\"fixed\"", "output.path=\"" + path + "\""}, "settle study");
  const io::GrowthConfig& g = su->g;
  const GrowthPlan& plan = su->plan;
  CollisionSettings settle = g.collision;
  settle.fixed_duration = false;

  std::ostringstream rows;
  std::optional<std::pair<SphereStore, CollisionRecord>> shadow;  // settle run of the pending collision
  GrowthCallbacks cb;
  cb.on_stage = [&](const GrowthState& st) {
    if (shadow) {  // st.aggregate is the fixed-duration result of the same collision
      const SphereStore& a = shadow->first;
      const CollisionRecord& ra = shadow->second;
      const CollisionRecord& rb = st.records.back();
      const double disp = non_rigid_displacement(a.pos, st.aggregate.pos) / plan.radii.r0;
      const bench::ContactChange ch =
          bench::contact_change(bench::contact_set(a.pos, a.radius, settle.connect_factor),
                                bench::contact_set(st.aggregate.pos, st.aggregate.radius, settle.connect_factor));
      char line[512];
      std::snprintf(line, sizeof line, "| %d | %u | %zu | %.3g | %.3g | %llu | %llu | %u/%u | %.2e | %zu | %zu |\n", seed,
                    rb.index, a.size(), ra.speed, ra.simulated_time, static_cast<unsigned long long>(ra.steps),
                    static_cast<unsigned long long>(rb.steps), ra.retries, rb.retries, disp, ch.made, ch.broken);
      rows << line;
      std::fputs(line, stdout);
      std::fflush(stdout);
    }
    shadow.reset();
    if (st.projectiles_used < plan.C) {
      SphereStore a = st.aggregate;
      const std::uint32_t p = st.projectiles_used;
      const CollisionRecord ra = collide(a, draw_projectile(plan, p), g.engine, settle, plan.seed, p, {}, plan.weld);
      shadow.emplace(std::move(a), ra);
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<GrowthState> start = bench::settle_start(*su, args.settle_until);
  if (start) cb.on_stage(*start);  // the shadow of the first compared collision
  const GrowthState st = grow(plan, g.engine, g.collision, cb, std::move(start));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  bench::write_study_aggregate(path, "dustagg settle_study (fixed-duration growth; wall time includes the settle shadow runs)",
                               *su, st, wall, args.settle_until);
  return rows.str();
}

}  // namespace

int main(int argc, char** argv) try {
  const Args args = parse(argc, argv);
  std::filesystem::create_directories(args.out);
  std::printf("| seed | collision | N after | speed [cm/s] | t_settle [s] | steps settle | steps fixed | retries s/f | "
              "max non-rigid displacement [r0] | contacts made | contacts broken |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  // N and M name the files, so that studies of several sizes can share a directory
  Config probe = args.config_file.empty() ? Config{} : Config::from_file(args.config_file);
  for (const auto& s : args.sets) probe.set(s);
  const io::GrowthConfig pg = io::read_growth_config(probe);
  const std::uint32_t plan_n = pg.plan.N, plan_m = pg.plan.M;
  for (int seed = args.first_seed; seed < args.first_seed + args.seeds; ++seed) {
    char name[64];
    std::snprintf(name, sizeof name, "seed%03d", seed);
    // pure fixed-duration growth (an ensemble for study b) or a settle/fixed hybrid
    const std::string prefix = (args.settle_until > 0 ? "from" + std::to_string(args.settle_until) + "_" : "fixed_") +
                               "N" + std::to_string(plan_n) + "_M" + std::to_string(plan_m) + "_";
    const std::string path = args.out + "/" + prefix + name + ".txt";
    const std::string rows_path = args.out + "/rows_" + prefix + name + ".md";
    if (std::filesystem::exists(path + ".json") && std::filesystem::exists(rows_path)) {
      std::ifstream in(rows_path);
      std::stringstream ss;
      ss << in.rdbuf();
      std::fputs(ss.str().c_str(), stdout);
      continue;
    }
    const std::string rows = run_seed(args, seed, path);
    io::write_file_atomically(rows_path, rows);
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "settle_study: %s\n", e.what());
  return 1;
}
