#include "growth/settle_criterion.hpp"

namespace dustagg {

SettleCriterion::SettleCriterion(const SettleParams& p, double dt, std::uint64_t max_steps,
                                 std::uint64_t first_signature)
    : p_(p), window_steps_(window_steps(p.window, dt)), max_steps_(max_steps), last_signature_(first_signature) {}

bool SettleCriterion::observe(const CollisionCheck& c) {
  if (settled_) return true;
  const bool calm = c.signature == last_signature_ && energy_ratio(c) < 1.0;
  last_signature_ = c.signature;
  if (!calm) {
    calm_since_ = c.steps;
    near_taken_ = false;
    return false;
  }
  if (c.steps - calm_since_ < window_steps_) return false;
  if (!(p_.near_gap > 0.0)) return settled_ = true;
  if (!near_taken_) {
    take_near_pairs(*c.spheres, c.steps);
    return false;
  }
  if (c.steps - near_since_ < window_steps_) return false;
  if (!near_pair_closing(*c.spheres, c.steps)) return settled_ = true;
  ++near_restarts_;
  take_near_pairs(*c.spheres, c.steps);
  return false;
}

void SettleCriterion::take_near_pairs(const SphereStore& s, std::uint64_t steps) {
  near_.clear();
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (s.body[i] >= 0 && s.body[i] == s.body[j]) continue;  // members of one rigid body
      const double sr = s.radius[i] + s.radius[j];
      const double band = sr * (1.0 + p_.near_gap);
      const Vec3 dx = s.pos[j] - s.pos[i];
      const double d2 = norm2(dx);
      if (d2 >= band * band || d2 <= sr * sr) continue;
      near_.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), std::sqrt(d2) - sr});
    }
  near_since_ = steps;
  near_taken_ = true;
}

bool SettleCriterion::near_pair_closing(const SphereStore& s, std::uint64_t steps) const {
  const double elapsed = static_cast<double>(steps - near_since_);
  const double remaining = steps < max_steps_ ? static_cast<double>(max_steps_ - steps) : 0.0;
  for (const NearPair& q : near_) {
    const double gap = norm(s.pos[q.j] - s.pos[q.i]) - (s.radius[q.i] + s.radius[q.j]);
    const double rate = (q.gap - gap) / elapsed;  // closing speed [cm / step]
    if (rate > 0.0 && gap <= rate * remaining) return true;
  }
  return false;
}

void SettleCriterion::save_state(ByteWriter& w) const {
  w.put(last_signature_);
  w.put(calm_since_);
  w.put(settled_);
  w.put(near_taken_);
  w.put(near_since_);
  w.put(near_);
  w.put(near_restarts_);
}

void SettleCriterion::restore_state(ByteReader& r) {
  r.get(last_signature_);
  r.get(calm_since_);
  r.get(settled_);
  r.get(near_taken_);
  r.get(near_since_);
  r.get(near_);
  r.get(near_restarts_);
}

}  // namespace dustagg
