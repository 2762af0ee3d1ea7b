#include "growth/ballistic_sticking.hpp"

#include <cmath>

namespace dustagg {

std::optional<double> ray_touch(const Vec3& p, const Vec3& u, double rp, const Vec3& x, double r) {
  // |p + t u - x| = rp + r:  t^2 - 2 t (u.w) + |w|^2 - R^2 = 0, w = x - p
  const Vec3 w = x - p;
  const double R = rp + r;
  const double b = dot(u, w);
  const double c = norm2(w) - R * R;
  const double disc = b * b - c;
  if (disc < 0.0) return std::nullopt;
  const double t = b - std::sqrt(disc);  // the first root: entering contact
  if (t < 0.0) return std::nullopt;      // already overlapping or behind: not a forward touch
  return t;
}

std::optional<double> first_touch(const std::vector<Vec3>& target_pos, const std::vector<double>& target_r,
                                  const std::vector<Vec3>& proj_pos, const std::vector<double>& proj_r,
                                  const Vec3& u) {
  std::optional<double> best;
  for (std::size_t k = 0; k < proj_pos.size(); ++k)
    for (std::size_t i = 0; i < target_pos.size(); ++i) {
      const auto t = ray_touch(proj_pos[k], u, proj_r[k], target_pos[i], target_r[i]);
      if (t && (!best || *t < *best)) best = t;
    }
  return best;
}

}  // namespace dustagg

#include <algorithm>

#include "core/error.hpp"

namespace dustagg {

StickResult stick_projectile(const std::vector<Vec3>& target_pos, const std::vector<double>& target_r,
                             const std::vector<Vec3>& proj_rel, const std::vector<double>& proj_r, Rng& rng,
                             double start_gap, std::uint32_t max_redraws) {
  // target centre of mass (volume-weighted = mass-weighted for one density) and radius R_t
  Vec3 cm{};
  double vol = 0.0;
  for (std::size_t i = 0; i < target_pos.size(); ++i) {
    const double v = target_r[i] * target_r[i] * target_r[i];
    cm += v * target_pos[i];
    vol += v;
  }
  cm /= vol;
  double r_t = 0.0, reach = 0.0;
  for (std::size_t i = 0; i < target_pos.size(); ++i) {
    r_t = std::max(r_t, norm(target_pos[i] - cm));
    reach = std::max(reach, norm(target_pos[i] - cm) + target_r[i]);
  }
  double proj_reach = 0.0;
  for (std::size_t k = 0; k < proj_rel.size(); ++k) proj_reach = std::max(proj_reach, norm(proj_rel[k]) + proj_r[k]);
  const double back = 2.0 * (reach + proj_reach);

  StickResult res;
  res.target_radius = r_t;
  std::vector<Vec3> start(proj_rel.size());
  std::vector<double> inflated(proj_r.size());
  for (std::size_t k = 0; k < proj_r.size(); ++k) inflated[k] = proj_r[k] + start_gap;
  const double back_gap = back + 2.0 * start_gap;
  for (;;) {
    const Aim aim = random_aim(rng, r_t);
    const Vec3 origin = cm + aim.offset - back_gap * aim.direction;
    for (std::size_t k = 0; k < proj_rel.size(); ++k) start[k] = origin + proj_rel[k];
    const auto t = first_touch(target_pos, target_r, start, proj_r, aim.direction);
    if (t) {
      // spheres grown by start_gap touch first where the true gap is start_gap
      const double t0 = start_gap > 0.0 ? first_touch(target_pos, target_r, start, inflated, aim.direction).value_or(*t) : *t;
      res.positions.resize(start.size());
      res.start.resize(start.size());
      for (std::size_t k = 0; k < start.size(); ++k) {
        res.positions[k] = start[k] + *t * aim.direction;
        res.start[k] = start[k] + t0 * aim.direction;
      }
      res.direction = aim.direction;
      res.offset = norm(aim.offset);
      return res;
    }
    if (++res.misses > max_redraws)
      throw RuntimeFailure("sequential sticking: " + std::to_string(max_redraws) + " aims in a row missed the target");
  }
}

}  // namespace dustagg
