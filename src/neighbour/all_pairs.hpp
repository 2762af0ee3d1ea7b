#pragma once
// The exact pair source: every pair i < j, no cutoff. O(N^2); kept as the
// validation reference for the cutoff list and for small systems. Offers the
// same row interface as VerletList: the partners of i are i+1 ... N-1.
#include <cstdint>
#include <numeric>
#include <span>
#include <vector>

#include "state/sphere_store.hpp"

namespace dustagg {

class AllPairs {
 public:
  bool update(const SphereStore& s) {
    if (iota_.size() != s.size()) {
      iota_.resize(s.size());
      std::iota(iota_.begin(), iota_.end(), 0u);
    }
    return false;
  }
  void invalidate() {}
  std::span<const std::uint32_t> row(std::uint32_t i) const {
    return {iota_.data() + i + 1, iota_.size() - i - 1};
  }
  std::span<const std::uint32_t> far_row(std::uint32_t) const { return {}; }
  bool has_far() const { return false; }
  std::uint32_t rows() const { return static_cast<std::uint32_t>(iota_.size()); }
  std::size_t longest_row() const { return iota_.empty() ? 0 : iota_.size() - 1; }
  template <class F>
  void for_each_pair(const SphereStore& s, F&& f) const {
    const auto n = static_cast<std::uint32_t>(s.size());
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j) f(i, j);
  }
  static constexpr bool exact = true;

 private:
  std::vector<std::uint32_t> iota_;
};

}  // namespace dustagg
