#include "integrator/engine.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "rigid/rigid_integrator.hpp"

namespace dustagg {

void validate(const EngineSettings& e) {
  validate(e.contact);
  if (!std::isfinite(e.dt) || e.dt <= 0.0) throw ConfigError("engine.dt", number_text(e.dt), "must be > 0 [s]");
  if (!e.exact_pairs) {
    if (!(e.gap_cutoff > 0.0)) throw ConfigError("engine.cutoff_gap", number_text(e.gap_cutoff), "must be > 0");
    if (!(e.skin > 0.0) || !std::isfinite(e.skin)) throw ConfigError("engine.skin", number_text(e.skin), "must be > 0");
    if (!(e.near_gap > 0.0)) throw ConfigError("engine.far_gap", number_text(e.near_gap), "must be > 0");
    if (e.near_gap < e.gap_cutoff && !(e.far_refresh > 0.0 && std::isfinite(e.far_refresh)))
      throw ConfigError("engine.far_refresh", number_text(e.far_refresh), "must be > 0");
  }
}

namespace {
std::variant<AllPairs, VerletList> make_source(const EngineSettings& e) {
  if (e.exact_pairs) return AllPairs{};
  return VerletList(e.gap_cutoff, e.skin, e.near_gap);
}
}  // namespace

Engine::Engine(SphereStore& spheres, EngineSettings settings, rigid::BodyStore* bodies)
    : s_(spheres), bodies_(bodies), cfg_(settings), source_(make_source(settings)) {
  cfg_.contact.dt = cfg_.dt;  // the spring law integrates each contact's slip over a step
  validate(cfg_);
  if (bodies_) {
    if (s_.body.size() != s_.size()) throw std::invalid_argument("engine: SphereStore::body has the wrong size");
    for (std::size_t j = 0; j < bodies_->size(); ++j)
      for (const std::uint32_t i : bodies_->members(j))
        if (i >= s_.size() || s_.body[i] < 0)
          throw std::invalid_argument("engine: body member " + std::to_string(i) + " is not a welded sphere");
  }
  reset_after_edit();
}

void Engine::reset_after_edit() {
  s_.pos_prev = s_.pos;
  pair_forces_.clear_history();
  std::visit([](auto& src) { src.invalidate(); }, source_);
  forces();
  if (has_bodies()) rigid::reduce_forces(*bodies_, s_);  // F, tau at t^n for the first half-kick
}

void Engine::forces() {
  std::visit(
      [&](auto& src) {
        src.update(s_);
        last_ = pair_forces_.compute(s_, cfg_.contact, effective_cutoff(), src, far_due(src, true) || !src.has_far());
      },
      source_);
}

template <class Source>
bool Engine::far_due(const Source& src, bool rebuilt) {
  if (!src.has_far()) return false;
  bool due = rebuilt || pos_at_far_.size() != s_.size();
  if (!due) {
    const double lim2 = cfg_.far_refresh * cfg_.far_refresh;
    const Vec3* x = s_.pos.data();
    const Vec3* x0 = pos_at_far_.data();
    for (std::size_t i = 0; i < s_.size() && !due; ++i) due = norm2(x[i] - x0[i]) > lim2;
  }
  if (due) {
    pos_at_far_ = s_.pos;
    ++far_refreshes_;
  }
  return due;
}

std::uint64_t Engine::list_builds() const {
  if (const auto* v = std::get_if<VerletList>(&source_)) return v->builds();
  return 0;
}

void Engine::save_state(ByteWriter& w) const {
  w.put(static_cast<std::uint64_t>(s_.size()));
  w.put(static_cast<std::uint64_t>(bodies_ ? bodies_->size() : 0));
  w.put(cfg_.dt);
  w.put(static_cast<std::uint64_t>(source_.index()));
  dustagg::save_state(w, s_);
  if (bodies_) rigid::save_state(w, *bodies_);
  w.put(time_);
  w.put(steps_);
  w.put(far_refreshes_);
  w.put(pos_at_far_);
  w.put(last_);
  std::visit([&](const auto& src) { src.save_state(w); }, source_);
  pair_forces_.save_state(w);
}

void Engine::restore_state(ByteReader& r) {
  const auto spheres = r.get<std::uint64_t>();
  const auto bodies = r.get<std::uint64_t>();
  const auto dt = r.get<double>();
  const auto source = r.get<std::uint64_t>();
  const std::uint64_t own_bodies = bodies_ ? bodies_->size() : 0;
  if (spheres != s_.size() || bodies != own_bodies || std::memcmp(&dt, &cfg_.dt, sizeof dt) != 0 ||
      source != source_.index())
    throw std::invalid_argument("engine: the state is of another run (" + std::to_string(spheres) + " spheres, " +
                                std::to_string(bodies) + " bodies, dt " + number_text(dt) + " s; this engine has " +
                                std::to_string(s_.size()) + ", " + std::to_string(own_bodies) + ", " +
                                number_text(cfg_.dt) + " s)");
  dustagg::restore_state(r, s_);
  if (bodies_) rigid::restore_state(r, *bodies_);
  r.get(time_);
  r.get(steps_);
  r.get(far_refreshes_);
  r.get(pos_at_far_);
  r.get(last_);
  std::visit([&](auto& src) { src.restore_state(r); }, source_);
  pair_forces_.restore_state(r);
  if (s_.size() != spheres || (bodies_ && bodies_->size() != bodies))
    throw std::invalid_argument("engine: the state's arrays do not have the sizes it names");
}

Diagnostics Engine::diagnostics() const {
  Diagnostics d =
      std::visit([&](const auto& src) { return measure(s_, cfg_.contact, effective_cutoff(), src); }, source_);
  if (cfg_.contact.sliding_law == SlidingLaw::spring) d.potential_spring = pair_forces_.spring_energy(cfg_.contact);
  return d;
}

std::uint64_t Engine::run(std::uint64_t n, std::uint64_t every, const StopCheck& stop) {
  const bool bodies = has_bodies();
  return std::visit(
      [&](auto& src) { return bodies ? run_with<true>(src, n, every, stop) : run_with<false>(src, n, every, stop); },
      source_);
}

template <bool Bodies, class Source>
std::uint64_t Engine::run_with(Source& src, std::uint64_t n, std::uint64_t every, const StopCheck& stop) {
  const double dt = cfg_.dt;
  const double cutoff = effective_cutoff();
  const std::size_t ns = s_.size();
  Vec3* __restrict x = s_.pos.data();
  Vec3* __restrict xp = s_.pos_prev.data();
  Vec3* __restrict v = s_.vel.data();
  Vec3* __restrict w = s_.omega.data();
  const Vec3* f = s_.force.data();
  const Vec3* t = s_.torque.data();
  std::vector<double> half_inv_m(ns), half_inv_i(ns);
  for (std::size_t i = 0; i < ns; ++i) {
    half_inv_m[i] = 0.5 * dt / s_.mass[i];
    half_inv_i[i] = 0.5 * dt / s_.inertia[i];
  }
  auto kick = [&] {
    for (std::size_t i = 0; i < ns; ++i) {
      v[i] += f[i] * half_inv_m[i];
      w[i] += t[i] * half_inv_i[i];
    }
  };
  // With bodies, the free spheres' loops run over the free ones only.
  std::vector<std::uint32_t> free;
  if constexpr (Bodies) {
    for (std::size_t i = 0; i < ns; ++i)
      if (s_.body[i] < 0) free.push_back(static_cast<std::uint32_t>(i));
  }
  auto kick_free = [&] {
    for (const std::uint32_t i : free) {
      v[i] += f[i] * half_inv_m[i];
      w[i] += t[i] * half_inv_i[i];
    }
  };
  std::uint64_t done = 0;
  while (done < n) {
    if constexpr (Bodies) {
      kick_free();
      rigid::half_kick(*bodies_, dt);
      rigid::drift(*bodies_, dt);
      rigid::update_members(*bodies_, s_, rigid::History::save);
      for (const std::uint32_t i : free) {
        xp[i] = x[i];
        x[i] += v[i] * dt;
      }
    } else {
      kick();
      for (std::size_t i = 0; i < ns; ++i) {
        xp[i] = x[i];
        x[i] += v[i] * dt;
      }
    }
    const bool rebuilt = src.update(s_);
    last_ = pair_forces_.compute(s_, cfg_.contact, cutoff, src, far_due(src, rebuilt));
    if constexpr (Bodies) {
      rigid::reduce_forces(*bodies_, s_);
      kick_free();
      rigid::half_kick(*bodies_, dt);
      rigid::update_member_velocities(*bodies_, s_);
    } else {
      kick();
    }
    ++done;
    ++steps_;
    time_ = static_cast<double>(steps_) * dt;
    if (every && done % every == 0 && stop && stop(*this)) break;
  }
  return done;
}

}  // namespace dustagg
