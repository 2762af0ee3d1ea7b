#pragma once
// Wall time left in a growth by collisions, for the progress line.
//
// A collision's cost is its steps times the spheres in motion: collision k
// (1 = the first) moves (k + 1) M spheres. The pace, in particle-steps per
// second of wall time, is this run's own (a resumed run may sit on another
// machine or share it differently); the steps per collision still to come
// are the mean over the last `window` collisions of the whole growth, a
// resumed one's earlier collisions included (a collision it went on with
// from a stop inside it counts in the pace with the steps this run did of
// it). Steps per collision are heavy tailed (a few run to the cap), so one
// such collision moves the estimate by about 1/window of itself instead of
// setting it, as it would if only this run's few collisions counted. A second estimate, for long growths, takes
// the steps of each collision to come to be the cap's (remaining_seconds_at_cap).
// --stop-before weighs a collision's own steps to the cap, known once it has
// started, at seconds_per_particle_step (growth_run.cpp).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>

#include "growth/collision.hpp"

namespace dustagg {

// What one run did of a growth's collisions: records[first] on, less the
// `steps_before` steps of records[first] that earlier runs did (a collision
// this run went on with from a stop inside it, cli/growth_run.cpp).
struct RunPart {
  RunPart(std::size_t first_record = 0, double steps_done_before = 0.0)  // NOLINT: a record count reads as one
      : first(first_record), steps_before(steps_done_before) {}
  std::size_t first;
  double steps_before;
};

// Wall time per particle-step of this run (collisions run.first + 1 ...
// of records, less run.steps_before of the first; collision k moves (k + 1)
// M spheres), or 0 where there is nothing to go on: no collision in this
// run yet, or no time measured.
inline double seconds_per_particle_step(std::span<const CollisionRecord> records, RunPart run, std::uint32_t M,
                                        double wall_of_run) {
  const std::size_t done = records.size();
  if (done <= run.first || !(wall_of_run > 0.0)) return 0.0;
  double run_work = -run.steps_before * (records[run.first].index + 1.0) * M;  // particle-steps of this run
  for (std::size_t k = run.first; k < done; ++k)
    run_work += static_cast<double>(records[k].steps) * (records[k].index + 1.0) * M;
  return run_work > 0.0 ? wall_of_run / run_work : 0.0;
}

namespace detail {
// The time left at this run's pace if each collision still to come
// (k = done + 1 ... C - 1, collision k moving (k + 1) M spheres) takes the
// mean of steps_of(record) over the last `window` collisions.
template <class StepsOf>
double remaining(std::span<const CollisionRecord> records, RunPart run, std::uint32_t M, std::uint32_t C,
                 double wall_of_run, std::size_t window, StepsOf steps_of) {
  const std::size_t done = records.size();
  if (done + 1 >= C || window == 0) return 0.0;  // nothing left
  const double pace = seconds_per_particle_step(records, run, M, wall_of_run);
  if (pace == 0.0) return 0.0;
  const std::size_t n = std::min(window, done);
  double steps = 0.0;
  for (std::size_t k = done - n; k < done; ++k) steps += steps_of(records[k]);
  steps /= static_cast<double>(n);
  double left = 0.0;
  for (std::size_t k = done + 1; k < C; ++k) left += (k + 1.0) * M;
  return steps * left * pace;
}
}  // namespace detail

// records: every collision of the growth so far (records[k - 1] is collision
// k); run: how many of them were done before this run started (and how
// many steps of the next, if this run went on with it);
// wall_of_run: this run's wall time so far [s]; M monomers per projectile,
// C projectiles in all. Returns 0 where there is nothing to go on (no
// collision in this run yet) or nothing left.
inline double remaining_seconds(std::span<const CollisionRecord> records, RunPart run, std::uint32_t M,
                                std::uint32_t C, double wall_of_run, std::size_t window = 20) {
  return detail::remaining(records, run, M, C, wall_of_run, window,
                           [](const CollisionRecord& r) { return static_cast<double>(r.steps); });
}

// The same if every collision still to come ran to the cap, max_time [s], at
// the time steps of the last `window` collisions (steps = max_time times their
// mean 1 / dt). Below N ~ 100 collisions settle early and their steps grow
// with N, so remaining_seconds() runs low there, for a long growth by far
// (from N = 10-50 of the N = 300 growths, 0.01-0.62 of the work that
// followed); above, collisions run close to the cap, so this estimates the
// rest of a long growth better (0.5-1.3 of it from N = 10-100), and for a
// growth to N ~ 100 runs high (1.1-1.4): scripts/eta_backtest.py.
inline double remaining_seconds_at_cap(std::span<const CollisionRecord> records, RunPart run, std::uint32_t M,
                                       std::uint32_t C, double wall_of_run, double max_time,
                                       std::size_t window = 20) {
  if (!(max_time > 0.0)) return 0.0;
  return detail::remaining(records, run, M, C, wall_of_run, window, [max_time](const CollisionRecord& r) {
    return r.dt > 0.0 ? max_time / r.dt : 0.0;
  });
}

// A duration for a person to read: seconds below 2 min, minutes below 2 h,
// hours below 2 days, then days ("2.2 d" reads better than "186709 s").
inline std::string readable_duration(double seconds) {
  char buf[32];
  if (seconds < 120.0) std::snprintf(buf, sizeof buf, "%.0f s", seconds);
  else if (seconds < 7200.0) std::snprintf(buf, sizeof buf, "%.0f min", seconds / 60.0);
  else if (seconds < 172800.0) std::snprintf(buf, sizeof buf, "%.1f h", seconds / 3600.0);
  else std::snprintf(buf, sizeof buf, "%.1f d", seconds / 86400.0);
  return buf;
}

}  // namespace dustagg
