#pragma once
// Verlet half list (pairs i < j, each i's partners sorted by j) built in O(N)
// with a spatial hash of cubic cells. A pair is listed when its surface gap is
// below gap_cutoff + skin and the two spheres are not members of the same
// rigid body (SphereStore::body[i] == body[j] >= 0); the list stays valid
// until some sphere has moved more than skin/2 since the build. The force loop applies the exact cutoff
// (gap < gap_cutoff) itself, so forces never depend on when the list was built.
//
// With a near gap g_near below the cutoff the list is split in two at each
// build: near pairs (gap < g_near + skin at the build) and far pairs (the
// rest). Until the next build a far pair cannot come closer than g_near, so
// it is never in contact and its (weak, smooth) vdW force can be refreshed
// less often than every step (see interaction/pair_forces.hpp).
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "core/byte_stream.hpp"
#include "state/sphere_store.hpp"

namespace dustagg {

class VerletList {
 public:
  VerletList(double gap_cutoff, double skin, double near_gap = std::numeric_limits<double>::infinity())
      : gap_cutoff_(gap_cutoff), skin_(skin), near_gap_(near_gap) {}

  // Rebuilds if needed; returns true if it rebuilt.
  bool update(const SphereStore& s);
  void invalidate() { valid_ = false; }
  void build(const SphereStore& s);
  // The list as it stands (rows, build positions, counters), bit for bit
  // (integrator/engine.hpp, Engine::save_state).
  void save_state(ByteWriter& w) const;
  void restore_state(ByteReader& r);

  template <class F>
  void for_each_pair(const SphereStore&, F&& f) const {
    const auto n = static_cast<std::uint32_t>(start_.size()) - 1;
    for (std::uint32_t i = 0; i < n; ++i) {
      for (std::uint32_t k = start_[i]; k < start_[i + 1]; ++k) f(i, partner_[k]);
      for (std::uint32_t k = far_start_[i]; k < far_start_[i + 1]; ++k) f(i, far_partner_[k]);
    }
  }

  std::span<const std::uint32_t> row(std::uint32_t i) const {
    return {partner_.data() + start_[i], start_[i + 1] - start_[i]};
  }
  std::span<const std::uint32_t> far_row(std::uint32_t i) const {
    return {far_partner_.data() + far_start_[i], far_start_[i + 1] - far_start_[i]};
  }
  bool has_far() const { return !far_partner_.empty(); }
  std::uint32_t rows() const { return static_cast<std::uint32_t>(start_.size()) - 1; }
  std::size_t longest_row() const { return longest_; }
  std::size_t pair_count() const { return partner_.size() + far_partner_.size(); }
  std::size_t near_pair_count() const { return partner_.size(); }
  std::uint64_t builds() const { return builds_; }
  double gap_cutoff() const { return gap_cutoff_; }
  double skin() const { return skin_; }
  static constexpr bool exact = false;

 private:
  double gap_cutoff_;
  double skin_;
  double near_gap_;
  bool valid_ = false;
  std::uint64_t builds_ = 0;
  std::size_t longest_ = 0;
  std::vector<std::uint32_t> start_{0};
  std::vector<std::uint32_t> partner_;
  std::vector<std::uint32_t> far_start_{0};
  std::vector<std::uint32_t> far_partner_;
  std::vector<Vec3> pos_at_build_;
  // scratch for the spatial hash
  std::vector<std::uint32_t> bucket_start_, bucket_items_, sphere_bucket_;
};

}  // namespace dustagg
