// Settle criteria watched on the fixed-duration reference (issue 3, study a).
//
// Grows aggregates exactly as `dustagg grow --set collision.duration=fixed`
// does and lets several settle criteria (settle_energy, settle_window pairs)
// watch every collision run (settle_criterion.hpp; near_gap too). A run stopped by a criterion is the same
// trajectory as the fixed-duration run up to its stop (nothing in a check
// changes the state), so the state at the check where a criterion would stop
// *is* the end state of the run it would stop: one fixed-duration run measures
// any number of criteria (settle_study measures one, by running it).
// For every collision and criterion:
//   - t_stop and steps up to it (the run to max_time if it never settles);
//   - what still happened after it: the largest sphere displacement between
//     the state at t_stop and the final state after removing the best-fit
//     rigid motion (Kabsch), in r0; contacts (d < connect_factor (ri+rj))
//     made or broken; touching pairs (d < ri + rj, what the coordination
//     number counts) made or broken; whether the state at t_stop is one
//     connected piece.
// For the first criterion, every pair touching at the end but not at its stop
// (OUT/late_touch_<name>.csv): its gap / (ri + rj) at the stop, 1e-5, 3e-5 and
// 1e-4 s later and at the end, and t_touch, from when on it touched.
// And per collision, from snapshots every --snapshot-every seconds: t_struct,
// the time after which the structure stayed final (every later snapshot within
// 0.01 r0 of the final state, same contact set).
// The fixed-duration aggregates are written as OUT/fixed_N<N>_M<M>_seedNNN.txt
// (+ .json) for the ensemble study; the rows as OUT/criteria_<name>.csv, one per
// seed; a seed whose files exist is skipped (an interrupted study resumes).
// scripts/criteria_summary.py OUT summarises them.
//
//   build/release/bench/settle_criteria --out DIR --seeds S [--first-seed F]
//       [--settle-until N0] [--criterion ENERGY,WINDOW[,NEAR_GAP] ...] [--snapshot-every DT]
//       [--set key=value ...] [CONFIG.toml]
// Without --criterion: settle_energy 1e-6, 1e-8, 1e-9, 1e-10 x window 2e-6,
// 1e-5, 5e-5 s x near_gap 0, 0.01 (settle_criterion.hpp). --settle-until N0 as in settle_study (first N0 monomers by the
// configured criterion, not compared; files OUT/fromN0_...).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "growth/collision.hpp"
#include "growth/connectivity.hpp"
#include "growth/grow.hpp"
#include "growth/rigid_motion.hpp"
#include "growth/settle_criterion.hpp"
#include "io/aggregate_file.hpp"
#include "io/atomic_file.hpp"
#include "io/growth_records.hpp"
#include "io/json_util.hpp"
#include "contact_sets.hpp"
#include "positive_number.hpp"
#include "study_setup.hpp"

using namespace dustagg;

namespace {

using bench::contact_change;
using bench::contact_set;
using bench::ContactSet;

using CriterionSpec = SettleParams;

struct Args : bench::CommonArgs {
  double snapshot_every = 1e-6;
  std::vector<CriterionSpec> criteria;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    if (bench::parse_common(a, argc, argv, i)) continue;
    const std::string s = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw ConfigError(s, "(nothing)", "needs a value");
      return argv[++i];
    };
    if (s == "--snapshot-every") a.snapshot_every = bench::parse_positive(s, value());
    else if (s == "--criterion") {
      const std::string v = value();  // ENERGY,WINDOW[,NEAR_GAP]
      const auto c1 = v.find(',');
      if (c1 == std::string::npos)
        throw ConfigError(s, v, "ENERGY,WINDOW[,NEAR_GAP] (settle_energy [-], settle_window [s], near_gap [-])");
      const auto c2 = v.find(',', c1 + 1);
      CriterionSpec c;
      c.energy = bench::parse_positive(s + " energy", v.substr(0, c1));
      c.window = bench::parse_positive(s + " window", v.substr(c1 + 1, c2 == std::string::npos ? std::string::npos : c2 - c1 - 1));
      if (c2 != std::string::npos) c.near_gap = bench::parse_positive(s + " near_gap", v.substr(c2 + 1));
      a.criteria.push_back(c);
    } else
      throw ConfigError("argument", s,
                        "--out DIR, --seeds S, --first-seed F, --settle-until N0, --criterion E,W[,G], --snapshot-every DT, "
                        "--set key=value, CONFIG.toml");
  }
  bench::check_common(a);
  if (a.criteria.empty())
    for (double g : {0.0, 0.01})
      for (double e : {1e-6, 1e-8, 1e-9, 1e-10})
        for (double w : {2e-6, 1e-5, 5e-5}) a.criteria.push_back({e, w, g});
  return a;
}

// What the criteria and the snapshots saw of the last attempt of one collision.
class Watcher {
 public:
  Watcher(const std::vector<CriterionSpec>& specs, double snapshot_every, double connect_factor)
      : specs_(specs), every_(snapshot_every), connect_factor_(connect_factor) {}

  void operator()(const CollisionCheck& c) {
    if (!started_ || c.attempt != attempt_) start(c);
    const SphereStore& s = *c.spheres;
    for (std::size_t k = 0; k < specs_.size(); ++k) {
      if (stops_[k]) continue;
      if (criteria_[k].observe(c)) stops_[k] = Stop{c.time, c.steps, s.pos, is_connected(s, connect_factor_)};
    }
    if (c.time >= next_snapshot_) {
      snapshots_.push_back({c.time, s.pos});
      next_snapshot_ = c.time + every_;
    }
  }

  struct Stop {
    double time;
    std::uint64_t steps;
    std::vector<Vec3> pos;
    bool connected;
  };
  struct Snapshot {
    double time;
    std::vector<Vec3> pos;
  };
  const std::vector<std::optional<Stop>>& stops() const { return stops_; }
  const std::vector<Snapshot>& snapshots() const { return snapshots_; }

 private:
  void start(const CollisionCheck& c) {
    started_ = true;
    attempt_ = c.attempt;
    criteria_.clear();
    for (const auto& sp : specs_)
      criteria_.emplace_back(sp, c.dt, c.max_steps, c.start_signature);
    stops_.assign(specs_.size(), std::nullopt);
    snapshots_.clear();
    next_snapshot_ = 0.0;
  }

  std::vector<CriterionSpec> specs_;
  double every_;
  double connect_factor_;  // the contact graph of the connectivity test (collision.connect_factor)
  bool started_ = false;
  std::uint32_t attempt_ = 0;
  std::vector<SettleCriterion> criteria_;
  std::vector<std::optional<Stop>> stops_;
  std::vector<Snapshot> snapshots_;
  double next_snapshot_ = 0.0;
};

// One seed: the CSV rows (criteria, late touching pairs), and the
// fixed-duration aggregate written to `path`.
std::pair<std::string, std::string> run_seed(const Args& args, int seed, const std::string& path) {
  const auto su = bench::setup_study(args.config_file, args.sets, seed,
                                     {"collision.duration=\"fixed\"", "output.path=\"" + path + "\""}, "settle criteria study");
  const GrowthPlan& plan = su->plan;
  const io::GrowthConfig& g = su->g;
  const double r0 = plan.radii.r0, factor = g.collision.connect_factor;

  std::ostringstream rows, late;
  std::optional<Watcher> watcher;
  GrowthCallbacks cb;
  cb.on_progress = [&](const CollisionCheck& c) {
    if (watcher) (*watcher)(c);
  };
  cb.on_stage = [&](const GrowthState& st) {
    if (watcher && !st.records.empty()) {
      const CollisionRecord& rec = st.records.back();
      const SphereStore& fin = st.aggregate;
      const ContactSet fin_c = contact_set(fin.pos, fin.radius, factor);
      const ContactSet fin_touch = contact_set(fin.pos, fin.radius, 1.0);  // d < ri + rj: the coordination metric's
      // t_struct: from the last snapshot back, while the structure is final
      double t_struct = g.collision.max_time;
      const auto& snaps = watcher->snapshots();
      for (std::size_t k = snaps.size(); k-- > 0;) {
        const bool final = non_rigid_displacement(snaps[k].pos, fin.pos) < 0.01 * r0 &&
                           contact_set(snaps[k].pos, fin.radius, factor) == fin_c;
        if (!final) break;
        t_struct = snaps[k].time;
      }
      for (std::size_t k = 0; k < args.criteria.size(); ++k) {
        const auto& stop = watcher->stops()[k];
        double t_stop = rec.simulated_time, disp = 0.0;
        std::uint64_t steps = rec.steps;  // the fixed run's steps (all attempts)
        bench::ContactChange ch, touch;
        bool connected = true;
        if (stop) {
          t_stop = stop->time;
          steps = rec.steps - (static_cast<std::uint64_t>(std::llround(rec.simulated_time / rec.dt)) - stop->steps);
          disp = non_rigid_displacement(stop->pos, fin.pos) / r0;
          ch = contact_change(contact_set(stop->pos, fin.radius, factor), fin_c);
          touch = contact_change(contact_set(stop->pos, fin.radius, 1.0), fin_touch);
          connected = stop->connected;
        }
        char line[512];
        std::snprintf(line, sizeof line, "%d,%u,%zu,%.6g,%.6g,%llu,%u,%.6g,%g,%g,%g,%d,%.6g,%llu,%.6g,%zu,%zu,%zu,%zu,%d\n", seed,
                      rec.index, fin.size(), rec.speed, rec.dt, static_cast<unsigned long long>(rec.steps), rec.retries,
                      t_struct, args.criteria[k].energy, args.criteria[k].window, args.criteria[k].near_gap, stop ? 1 : 0, t_stop,
                      static_cast<unsigned long long>(steps), disp, ch.made, ch.broken, touch.made, touch.broken,
                      connected ? 1 : 0);
        rows << line;
      }
      // the first criterion's late touching pairs: how their gaps closed in the fixed run
      if (const auto& stop0 = watcher->stops()[0]) {
        const ContactSet st_touch = contact_set(stop0->pos, fin.radius, 1.0);
        for (const auto& [i, j] : fin_touch) {
          if (st_touch.count({i, j})) continue;
          const double sr = fin.radius[i] + fin.radius[j];
          auto gap = [&](const std::vector<Vec3>& x) { return (norm(x[j] - x[i]) - sr) / sr; };
          auto gap_at = [&](double t) {  // first snapshot at or after t (the final state if none)
            for (const auto& sn : snaps)
              if (sn.time >= t) return gap(sn.pos);
            return gap(fin.pos);
          };
          double t_touch = rec.simulated_time;
          for (std::size_t k = snaps.size(); k-- > 0 && gap(snaps[k].pos) < 0.0;) t_touch = snaps[k].time;
          char line[256];
          std::snprintf(line, sizeof line, "%d,%u,%zu,%zu,%.6g,%.4e,%.4e,%.4e,%.4e,%.4e,%.6g\n", seed, rec.index, i, j,
                        stop0->time, gap(stop0->pos), gap_at(stop0->time + 1e-5), gap_at(stop0->time + 3e-5),
                        gap_at(stop0->time + 1e-4), gap(fin.pos), t_touch);
          late << line;
        }
      }
      std::fprintf(stderr, "[settle_criteria seed %d] collision %u N=%zu v=%.3g cm/s t_struct=%.3g s\n", seed, rec.index,
                   fin.size(), rec.speed, t_struct);
    }
    watcher.emplace(args.criteria, args.snapshot_every, factor);  // for the next collision
  };
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<GrowthState> start = bench::settle_start(*su, args.settle_until);
  if (start) watcher.emplace(args.criteria, args.snapshot_every, factor);
  const GrowthState st = grow(plan, g.engine, g.collision, cb, std::move(start));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  bench::write_study_aggregate(path, "dustagg settle_criteria (fixed-duration growth watched by settle criteria)", *su, st,
                               wall, args.settle_until);
  return {rows.str(), late.str()};
}

}  // namespace

int main(int argc, char** argv) try {
  const Args args = parse(argc, argv);
  std::filesystem::create_directories(args.out);
  Config probe = args.config_file.empty() ? Config{} : Config::from_file(args.config_file);
  for (const auto& s : args.sets) probe.set(s);
  const io::GrowthConfig pg = io::read_growth_config(probe);
  const std::string header =
      "seed,collision,n_after,speed,dt,steps_fixed,retries,t_struct,settle_energy,settle_window,near_gap,stopped,t_stop,"
      "steps_stop,disp_r0,made,broken,touch_made,touch_broken,connected\n";
  for (int seed = args.first_seed; seed < args.first_seed + args.seeds; ++seed) {
    char name[64];
    std::snprintf(name, sizeof name, "seed%03d", seed);
    const std::string prefix = (args.settle_until > 0 ? "from" + std::to_string(args.settle_until) + "_" : "fixed_") +
                               "N" + std::to_string(pg.plan.N) + "_M" + std::to_string(pg.plan.M) + "_";
    const std::string path = args.out + "/" + prefix + name + ".txt";
    const std::string rows_path = args.out + "/criteria_" + prefix + name + ".csv";
    if (std::filesystem::exists(path + ".json") && std::filesystem::exists(rows_path)) {
      std::fprintf(stderr, "[settle_criteria] seed %d done before (%s)\n", seed, rows_path.c_str());
      continue;
    }
    const auto [rows, late] = run_seed(args, seed, path);
    io::write_file_atomically(args.out + "/late_touch_" + prefix + name + ".csv",
                              "seed,collision,i,j,t_stop,gap_stop,gap_stop_1e-5,gap_stop_3e-5,gap_stop_1e-4,gap_final,"
                              "t_touch\n" + late);
    io::write_file_atomically(rows_path, header + rows);
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "settle_criteria: %s\n", e.what());
  return 1;
}
