#include "neighbour/verlet_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace dustagg {
namespace {

std::uint64_t cell_hash(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
  std::uint64_t h = static_cast<std::uint64_t>(ix) * 0x9E3779B185EBCA87ULL;
  h ^= static_cast<std::uint64_t>(iy) * 0xC2B2AE3D27D4EB4FULL;
  h ^= static_cast<std::uint64_t>(iz) * 0x165667B19E3779F9ULL;
  return h ^ (h >> 29);
}

}  // namespace

bool VerletList::update(const SphereStore& s) {
  if (valid_ && pos_at_build_.size() == s.size()) {
    const double lim2 = 0.25 * skin_ * skin_;
    bool moved = false;
    for (std::size_t i = 0; i < s.size() && !moved; ++i) moved = norm2(s.pos[i] - pos_at_build_[i]) > lim2;
    if (!moved) return false;
  }
  build(s);
  return true;
}

void VerletList::build(const SphereStore& s) {
  const std::size_t n = s.size();
  ++builds_;
  valid_ = true;
  pos_at_build_ = s.pos;
  start_.assign(n + 1, 0);
  partner_.clear();
  far_start_.assign(n + 1, 0);
  far_partner_.clear();
  longest_ = 0;
  if (n < 2) return;

  const double r_max = s.max_radius();
  const double reach = gap_cutoff_ + skin_;  // listed when gap < reach
  const double cell = 2.0 * r_max + reach;
  const double inv_cell = 1.0 / cell;

  std::size_t table = 1;
  while (table < 2 * n) table <<= 1;
  const std::uint64_t mask = table - 1;

  std::vector<std::array<std::int64_t, 3>> coord(n);
  sphere_bucket_.resize(n);
  bucket_start_.assign(table + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = s.pos[i];
    coord[i] = {static_cast<std::int64_t>(std::floor(x.x * inv_cell)),
                static_cast<std::int64_t>(std::floor(x.y * inv_cell)),
                static_cast<std::int64_t>(std::floor(x.z * inv_cell))};
    sphere_bucket_[i] = static_cast<std::uint32_t>(cell_hash(coord[i][0], coord[i][1], coord[i][2]) & mask);
    ++bucket_start_[sphere_bucket_[i] + 1];
  }
  for (std::size_t b = 0; b < table; ++b) bucket_start_[b + 1] += bucket_start_[b];
  bucket_items_.resize(n);
  {
    std::vector<std::uint32_t> fill(bucket_start_.begin(), bucket_start_.end() - 1);
    for (std::uint32_t i = 0; i < n; ++i) bucket_items_[fill[sphere_bucket_[i]]++] = i;
  }

  // Welded spheres (SphereStore::body >= 0) exert no forces on members of
  // their own body, so such pairs never enter a row (the force loop then
  // needs no test for them). Without bodies this is the same list as ever.
  const std::int32_t* body = s.body.size() == n ? s.body.data() : nullptr;
  std::vector<std::uint32_t> mine;
  std::array<std::uint32_t, 27> buckets{};
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::int32_t bi = body ? body[i] : -1;
    int nb = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          buckets[nb++] = static_cast<std::uint32_t>(
              cell_hash(coord[i][0] + dx, coord[i][1] + dy, coord[i][2] + dz) & mask);
    std::sort(buckets.begin(), buckets.end());
    const auto end = std::unique(buckets.begin(), buckets.end());
    mine.clear();
    for (auto b = buckets.begin(); b != end; ++b) {
      for (std::uint32_t k = bucket_start_[*b]; k < bucket_start_[*b + 1]; ++k) {
        const std::uint32_t j = bucket_items_[k];
        if (j <= i || (bi >= 0 && body[j] == bi)) continue;
        const double lim = s.radius[i] + s.radius[j] + reach;
        if (norm2(s.pos[j] - s.pos[i]) < lim * lim) mine.push_back(j);
      }
    }
    std::sort(mine.begin(), mine.end());
    longest_ = std::max(longest_, mine.size());
    for (const std::uint32_t j : mine) {
      const double near = s.radius[i] + s.radius[j] + near_gap_ + skin_;
      if (norm2(s.pos[j] - s.pos[i]) < near * near) partner_.push_back(j);
      else far_partner_.push_back(j);
    }
    start_[i + 1] = static_cast<std::uint32_t>(partner_.size());
    far_start_[i + 1] = static_cast<std::uint32_t>(far_partner_.size());
  }
}

void VerletList::save_state(ByteWriter& w) const {
  w.put(valid_);
  w.put(builds_);
  w.put(static_cast<std::uint64_t>(longest_));
  w.put(start_);
  w.put(partner_);
  w.put(far_start_);
  w.put(far_partner_);
  w.put(pos_at_build_);
}

void VerletList::restore_state(ByteReader& r) {
  r.get(valid_);
  r.get(builds_);
  longest_ = static_cast<std::size_t>(r.get<std::uint64_t>());
  r.get(start_);
  r.get(partner_);
  r.get(far_start_);
  r.get(far_partner_);
  r.get(pos_at_build_);
}

}  // namespace dustagg
