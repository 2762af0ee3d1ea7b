#pragma once
// A progress line from inside a long collision. Above N ~ 100 one collision
// runs for most of an hour of wall time (N = 300: ~1e8 steps); the line after
// each collision alone would leave a user without a sign of life for that
// long. Fed every settle check (every collision.check_every steps), this
// says, once every `every` seconds of wall time since the attempt began or
// the last line: the simulated time against the cap, the steps, the
// contacts, the internal kinetic energy against the settle threshold's scale
// (settling needs it below collision.settle_energy), and the wall time the
// attempt would take more if it ran to the cap at its own pace so far.
// Wall time comes in as an argument, so the line is a pure function of what
// it was fed.
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>

#include "growth/progress_estimate.hpp"
#include "growth/settle_criterion.hpp"

namespace dustagg {

class CollisionProgressLine {
 public:
  // label: the prefix of the line; every: seconds of wall time between lines
  // (> 0); last_index: the number of the growth's last collision (C - 1).
  CollisionProgressLine(std::string label, double every, std::uint32_t last_index)
      : label_(std::move(label)), every_(every), last_index_(last_index) {}

  // The check c of collision `index`, at wall time `now` [s, any fixed
  // origin]: the line to show, if one is due. A new collision or attempt
  // starts the clock again.
  std::optional<std::string> at(const CollisionCheck& c, std::uint32_t index, double now) {
    if (index != index_ || c.attempt != attempt_ || !started_) {
      index_ = index;
      attempt_ = c.attempt;
      started_ = true;
      start_ = last_ = now;
      start_steps_ = c.steps;
      return std::nullopt;
    }
    if (now - last_ < every_) return std::nullopt;
    last_ = now;
    const double max_time = static_cast<double>(c.max_steps) * c.dt;
    const double done = c.steps > start_steps_ ? static_cast<double>(c.steps - start_steps_) : 0.0;
    const double left = c.max_steps > c.steps ? static_cast<double>(c.max_steps - c.steps) : 0.0;
    const double more = done > 0.0 ? left * (now - start_) / done : 0.0;
    const double energy = c.energy_scale > 0.0 ? c.internal_energy / c.energy_scale : 0.0;
    std::string attempt;
    if (c.attempt > 0) attempt = " attempt " + std::to_string(c.attempt + 1);
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "%s %u/%u in progress%s: t=%.4g s of %.4g s (%.0f%%) steps=%llu contacts=%u E_int/E=%.2g "
                  "wall %s, %s more at the cap",
                  label_.c_str(), index, last_index_, attempt.c_str(), c.time, max_time,
                  max_time > 0.0 ? 100.0 * c.time / max_time : 0.0, static_cast<unsigned long long>(c.steps),
                  c.contacts, energy, readable_duration(now - start_).c_str(), readable_duration(more).c_str());
    return std::string(buf);
  }

 private:
  std::string label_;
  double every_;
  std::uint32_t last_index_;
  bool started_ = false;
  std::uint32_t index_ = 0;
  std::uint32_t attempt_ = 0;
  double start_ = 0.0, last_ = 0.0;
  std::uint64_t start_steps_ = 0;
};

}  // namespace dustagg
