#pragma once
// The exact pair source: every pair i < j, no cutoff. O(N^2); kept as the
// validation reference for the cutoff list and for small systems. Offers the
// same row interface as VerletList: the partners of i are i+1 ... N-1.
//
// Rigid bodies: pairs of members of the same body (SphereStore::body[i] ==
// body[j] >= 0) exert no forces on each other and are left out. When the
// store holds any welded sphere, update() builds explicit rows (CSR) without
// those pairs; otherwise the rows are slices of one index sequence, as
// before. Either way the force loop sees only rows and carries no body test.
// The rows are rebuilt when the sphere count changes or after invalidate()
// (body ids are assumed fixed between the two).
#include <cstdint>
#include <numeric>
#include <span>
#include <vector>

#include "core/byte_stream.hpp"
#include "state/sphere_store.hpp"

namespace dustagg {

class AllPairs {
 public:
  bool update(const SphereStore& s) {
    if (valid_ && iota_.size() == s.size()) return false;
    valid_ = true;
    iota_.resize(s.size());
    std::iota(iota_.begin(), iota_.end(), 0u);
    build_explicit(s);
    return false;
  }
  void invalidate() { valid_ = false; }
  // Nothing to keep: the rows follow from the sphere set alone, and are built
  // again, the same, at the next update() (integrator/engine.hpp, Engine::save_state).
  void save_state(ByteWriter&) const {}
  void restore_state(ByteReader&) { valid_ = false; }
  std::span<const std::uint32_t> row(std::uint32_t i) const {
    if (explicit_) return {partner_.data() + start_[i], start_[i + 1] - start_[i]};
    return {iota_.data() + i + 1, iota_.size() - i - 1};
  }
  std::span<const std::uint32_t> far_row(std::uint32_t) const { return {}; }
  bool has_far() const { return false; }
  std::uint32_t rows() const { return static_cast<std::uint32_t>(iota_.size()); }
  std::size_t longest_row() const { return iota_.empty() ? 0 : iota_.size() - 1; }
  // Every pair the force loop sees (diagnostics). Before the first update()
  // (no rows yet) it offers all pairs of s minus the intra-body ones.
  template <class F>
  void for_each_pair(const SphereStore& s, F&& f) const {
    const auto n = static_cast<std::uint32_t>(s.size());
    if (valid_ && iota_.size() == n) {
      for (std::uint32_t i = 0; i < n; ++i)
        for (const std::uint32_t j : row(i)) f(i, j);
      return;
    }
    const bool bodies = s.body.size() == n;
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j)
        if (!bodies || s.body[i] < 0 || s.body[i] != s.body[j]) f(i, j);
  }
  bool explicit_rows() const { return explicit_; }
  static constexpr bool exact = true;

 private:
  void build_explicit(const SphereStore& s) {
    explicit_ = false;
    start_.clear();
    partner_.clear();
    const auto n = static_cast<std::uint32_t>(s.size());
    if (s.body.size() != n) return;
    bool any = false;
    for (const auto b : s.body) any = any || b >= 0;
    if (!any) return;
    explicit_ = true;
    start_.assign(n + 1, 0);
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::int32_t bi = s.body[i];
      for (std::uint32_t j = i + 1; j < n; ++j)
        if (bi < 0 || s.body[j] != bi) partner_.push_back(j);
      start_[i + 1] = static_cast<std::uint32_t>(partner_.size());
    }
  }
  bool valid_ = false;
  bool explicit_ = false;
  std::vector<std::uint32_t> iota_;
  std::vector<std::uint32_t> start_;    // explicit rows (bodies present)
  std::vector<std::uint32_t> partner_;
};

}  // namespace dustagg
