#pragma once
// Wall time left in a growth by collisions, for the progress line.
//
// A collision's cost is its steps times the spheres in motion: collision k
// (1 = the first) moves (k + 1) M spheres. The pace, in particle-steps per
// second of wall time, is this run's own (a resumed run may sit on another
// machine or share it differently); the steps per collision still to come
// are the mean over the last `window` collisions of the whole growth, a
// resumed one's earlier collisions included. Steps per collision are heavy
// tailed (a few run to the cap), so one such collision moves the estimate by
// about 1/window of itself instead of setting it, as it would if only this
// run's few collisions counted.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>

#include "growth/collision.hpp"

namespace dustagg {

// records: every collision of the growth so far (records[k - 1] is collision
// k); first_of_run: how many of them were done before this run started;
// wall_of_run: this run's wall time so far [s]; M monomers per projectile,
// C projectiles in all. Returns 0 where there is nothing to go on (no
// collision in this run yet) or nothing left.
inline double remaining_seconds(std::span<const CollisionRecord> records, std::size_t first_of_run, std::uint32_t M,
                                std::uint32_t C, double wall_of_run, std::size_t window = 20) {
  const std::size_t done = records.size();
  if (done <= first_of_run || !(wall_of_run > 0.0) || done + 1 >= C || window == 0) return 0.0;
  const auto spheres = [M](std::uint32_t k) { return static_cast<double>(k + 1) * M; };
  double run_work = 0.0;  // particle-steps of this run
  for (std::size_t k = first_of_run; k < done; ++k)
    run_work += static_cast<double>(records[k].steps) * spheres(records[k].index);
  if (!(run_work > 0.0)) return 0.0;
  const std::size_t n = std::min(window, done);
  double steps = 0.0;
  for (std::size_t k = done - n; k < done; ++k) steps += static_cast<double>(records[k].steps);
  steps /= static_cast<double>(n);
  // collisions k = done + 1 ... C - 1 are still to come
  double left = 0.0;
  for (std::uint32_t k = static_cast<std::uint32_t>(done) + 1; k < C; ++k) left += spheres(k);
  return steps * left * (wall_of_run / run_work);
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
