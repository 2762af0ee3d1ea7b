#pragma once
// Cell list for pair searches inside the metrics module (contacts in 3-D,
// overlapping discs in 2-D). Points are binned into cubic cells of side
// `cell`; every pair closer than `cell` lies in the same or adjacent cells.
// Cells are kept as a sorted list of integer coordinates, so memory is O(N)
// however sparse or elongated the set is; building costs O(N log N), and
// visiting pairs O(N k) for k neighbours per point.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <span>
#include <vector>

namespace dustagg::metrics {

template <int D>
class CellGrid {
 public:
  using Point = std::array<double, D>;
  using Key = std::array<std::int64_t, D>;

  CellGrid() = default;
  CellGrid(std::span<const Point> points, double cell) { build(points, cell); }

  // (Re)bins the points; keeps the allocated memory for the next call.
  void build(std::span<const Point> points, double cell) {
    const std::size_t n = points.size();
    cells_.clear();
    starts_.clear();
    keys_.resize(n);
    // Cell coordinates relative to the lowest point, clamped to 2^60 so that
    // the conversion to an integer is always defined. Clamping only merges
    // far cells (more candidate pairs, never fewer), so it stays correct.
    Point lo{};
    for (int d = 0; d < D; ++d) lo[d] = n ? points[0][d] : 0.0;
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < D; ++d) lo[d] = std::min(lo[d], points[i][d]);
    constexpr double kMaxCell = 1152921504606846976.0;  // 2^60
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < D; ++d)
        keys_[i][d] = static_cast<std::int64_t>(std::min(std::floor((points[i][d] - lo[d]) / cell), kMaxCell));
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), std::uint32_t{0});
    std::sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) {
      return keys_[a] < keys_[b] || (keys_[a] == keys_[b] && a < b);
    });
    for (std::size_t s = 0; s < n; ++s) {
      const Key& k = keys_[order_[s]];
      if (cells_.empty() || cells_.back() != k) {
        cells_.push_back(k);
        starts_.push_back(static_cast<std::uint32_t>(s));
      }
    }
    starts_.push_back(static_cast<std::uint32_t>(n));
  }

  // Calls f(i, j) once for every unordered pair {i, j}, i != j, in the same or
  // adjacent cells (a superset of the pairs closer than `cell`).
  template <class F>
  void for_each_candidate_pair(F&& f) const {
    const std::size_t nc = cells_.size();
    for (std::size_t c = 0; c < nc; ++c) {
      const std::uint32_t b0 = starts_[c], e0 = starts_[c + 1];
      for (std::uint32_t s = b0; s < e0; ++s)
        for (std::uint32_t t = s + 1; t < e0; ++t) f(order_[s], order_[t]);
      // Neighbour cells that sort after this one: each adjacent pair of
      // cells is visited once.
      Key off{};
      for_each_offset(0, off, [&](const Key& o) {
        Key k = cells_[c];
        for (int d = 0; d < D; ++d) k[d] += o[d];
        if (!(cells_[c] < k)) return;
        const auto it = std::lower_bound(cells_.begin() + static_cast<std::ptrdiff_t>(c) + 1, cells_.end(), k);
        if (it == cells_.end() || *it != k) return;
        const std::size_t c2 = static_cast<std::size_t>(it - cells_.begin());
        for (std::uint32_t s = b0; s < e0; ++s)
          for (std::uint32_t t = starts_[c2]; t < starts_[c2 + 1]; ++t) f(order_[s], order_[t]);
      });
    }
  }

 private:
  template <class G>
  static void for_each_offset(int d, Key& off, G&& g) {
    if (d == D) {
      g(off);
      return;
    }
    for (std::int64_t v = -1; v <= 1; ++v) {
      off[d] = v;
      for_each_offset(d + 1, off, g);
    }
  }

  std::vector<Key> keys_;
  std::vector<std::uint32_t> order_;
  std::vector<Key> cells_;
  std::vector<std::uint32_t> starts_;
};

}  // namespace dustagg::metrics
