#include "metrics/cross_section.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "core/constants.hpp"
#include "metrics/cell_grid.hpp"

namespace dustagg::metrics {

namespace {

constexpr double two_pi = 2.0 * constants::pi;

// Angles on a circle are handled as "diamond" pseudo-angles p in [0, 4): a
// monotone function of the true angle that needs no trigonometry,
//   p = y/(x+y) in quadrant 1, 1 - x/(y-x) in 2, 2 - y/(-x-y) in 3, 3 + x/(x-y) in 4.
// Merging covered intervals needs only their order; the true angle and its
// sine and cosine are computed only at the endpoints of the arcs that make
// up the union's boundary, which are far fewer than the overlapping pairs.
double pseudo_angle(double x, double y) {
  if (y >= 0.0) return x >= 0.0 ? (x + y > 0.0 ? y / (x + y) : 0.0) : 1.0 - x / (y - x);
  return x < 0.0 ? 2.0 - y / (-x - y) : 3.0 + x / (x - y);
}

// Unit vector (cos t, sin t) and angle t in [0, 2 pi] of pseudo-angle p.
struct Direction {
  double c, s, t;
};
Direction from_pseudo(double p) {
  double x, y;
  if (p < 1.0) {
    x = 1.0 - p;
    y = p;
  } else if (p < 2.0) {
    x = 1.0 - p;
    y = 2.0 - p;
  } else if (p < 3.0) {
    x = p - 3.0;
    y = 2.0 - p;
  } else {
    x = p - 3.0;
    y = p - 4.0;
  }
  const double len = std::sqrt(x * x + y * y);
  double t = std::atan2(y, x);
  if (t < 0.0 || p >= 3.999999999999) t += two_pi;  // p = 4 is the full turn
  if (p <= 0.0) t = 0.0;
  return {x / len, y / len, t};
}

struct Arc {
  double start, end;  // covered pseudo-angle interval, 0 <= start <= end <= 4
};

struct PairArc {
  std::uint32_t disc;
  Arc arc;
};

// Covered interval of a circle: centred on unit direction (ux, uy), half-width
// alpha with cos alpha = ca (0 < alpha < pi).
void add_covered(std::vector<PairArc>& out, std::uint32_t disc, double ux, double uy, double ca) {
  const double sa = std::sqrt(std::max(0.0, 1.0 - ca * ca));
  const double ps = pseudo_angle(ux * ca + uy * sa, uy * ca - ux * sa);  // rotated by -alpha
  const double pe = pseudo_angle(ux * ca - uy * sa, uy * ca + ux * sa);  // rotated by +alpha
  if (ps <= pe && ca < 0.0 && pe - ps < 2.0) {
    // Width 2 alpha > pi but the pseudo-angles look like a short interval:
    // impossible without wrapping; only round-off at p = 0 gets here.
    out.push_back({disc, {pe, 4.0}});
    out.push_back({disc, {0.0, ps}});
    return;
  }
  if (ps <= pe) {
    out.push_back({disc, {ps, pe}});
  } else {  // wraps through angle 0
    out.push_back({disc, {ps, 4.0}});
    out.push_back({disc, {0.0, pe}});
  }
}

// Green's-theorem contribution of the counter-clockwise arc from pseudo-angle
// p1 to p2 of circle d: 1/2 [R^2 (t2 - t1) + X R (sin t2 - sin t1) - Y R (cos t2 - cos t1)].
double arc_term(const Disc& d, double p1, double p2) {
  const Direction a = from_pseudo(p1), b = from_pseudo(p2);
  return 0.5 * (d.r * d.r * (b.t - a.t) + d.x * d.r * (b.s - a.s) - d.y * d.r * (b.c - a.c));
}

// Scratch memory reused across the directions of one orientation average.
struct Workspace {
  std::vector<CellGrid<2>::Point> points;
  CellGrid<2> grid;
  std::vector<char> covered;
  std::vector<PairArc> pair_arcs;
  std::vector<std::uint32_t> first, fill;
  std::vector<Arc> arcs;
  std::vector<Disc> discs;
};

double union_area(std::span<const Disc> discs, Workspace& ws) {
  const std::size_t n = discs.size();
  if (n == 0) return 0.0;
  double r_max = 0.0;
  for (const Disc& d : discs) {
    if (!(d.r > 0.0)) throw std::invalid_argument("union_area: disc radius must be > 0");
    r_max = std::max(r_max, d.r);
  }
  ws.points.resize(n);
  for (std::size_t i = 0; i < n; ++i) ws.points[i] = {discs[i].x, discs[i].y};
  ws.grid.build(ws.points, 2.0 * r_max * (1.0 + 1e-12));

  ws.covered.assign(n, 0);  // lies inside another single disc
  ws.pair_arcs.clear();
  auto& covered = ws.covered;
  auto& pair_arcs = ws.pair_arcs;
  ws.grid.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) {
    const Disc& a = discs[i];
    const Disc& b = discs[j];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double d2 = dx * dx + dy * dy;
    const double rsum = a.r + b.r;
    if (d2 >= rsum * rsum) return;  // apart or externally tangent: no covered arc
    const double d = std::sqrt(d2);
    const bool a_in_b = d <= b.r - a.r;
    const bool b_in_a = d <= a.r - b.r;
    if (a_in_b && b_in_a) {  // identical discs: keep the lower index
      covered[std::max(i, j)] = 1;
      return;
    }
    if (a_in_b) {
      covered[i] = 1;
      return;
    }
    if (b_in_a) {
      covered[j] = 1;
      return;
    }
    // Proper intersection (d > |ra - rb| >= 0, so d > 0). Half-angles of the
    // arcs of each circle inside the other, from the law of cosines.
    const double ca = std::clamp((a.r * a.r + d2 - b.r * b.r) / (2.0 * a.r * d), -1.0, 1.0);
    const double cb = std::clamp((b.r * b.r + d2 - a.r * a.r) / (2.0 * b.r * d), -1.0, 1.0);
    const double ux = dx / d, uy = dy / d;  // direction a -> b
    add_covered(pair_arcs, i, ux, uy, ca);
    add_covered(pair_arcs, j, -ux, -uy, cb);
  });

  // Group the covered arcs by disc (counting sort), then sort each disc's few
  // arcs by start.
  ws.first.assign(n + 1, 0);
  for (const PairArc& a : pair_arcs) ++ws.first[a.disc + 1];
  for (std::size_t i = 0; i < n; ++i) ws.first[i + 1] += ws.first[i];
  ws.fill.assign(ws.first.begin(), ws.first.end() - 1);
  ws.arcs.resize(pair_arcs.size());
  for (const PairArc& a : pair_arcs) ws.arcs[ws.fill[a.disc]++] = a.arc;

  double area = 0.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (covered[i]) continue;
    const Disc& d = discs[i];
    const auto begin = ws.arcs.begin() + ws.first[i], end = ws.arcs.begin() + ws.first[i + 1];
    if (begin == end) {  // isolated disc: the full circle
      area += constants::pi * d.r * d.r;
      continue;
    }
    std::sort(begin, end, [](const Arc& a, const Arc& b) { return a.start < b.start; });
    double reached = 0.0;  // the covered arcs, merged, reach up to here
    for (auto it = begin; it != end; ++it) {
      if (it->start > reached) area += arc_term(d, reached, it->start);
      reached = std::max(reached, it->end);
    }
    if (reached < 4.0) area += arc_term(d, reached, 4.0);
  }
  return area;
}

double projected_area(std::span<const Vec3> x, std::span<const double> r, const Vec3& direction, Workspace& ws) {
  const Vec3 n = direction / norm(direction);
  // Orthonormal basis (u, v) of the plane normal to n.
  const Vec3 helper = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  Vec3 u = cross(n, helper);
  u /= norm(u);
  const Vec3 v = cross(n, u);
  // Centre the projection: the Green's terms X R sin t then stay of the size
  // of the aggregate, not of its distance from the origin.
  Vec3 mean;
  for (const Vec3& p : x) mean += p;
  mean /= static_cast<double>(x.size());
  ws.discs.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec3 d = x[i] - mean;
    ws.discs[i] = {dot(d, u), dot(d, v), r[i]};
  }
  return union_area(ws.discs, ws);
}

}  // namespace

double union_area(std::span<const Disc> discs) {
  Workspace ws;
  return union_area(discs, ws);
}

std::vector<Vec3> fibonacci_directions(int n) {
  if (n < 1) throw std::invalid_argument("fibonacci_directions: need at least one direction");
  std::vector<Vec3> dirs(static_cast<std::size_t>(n));
  const double golden = constants::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / n;
    const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * k;
    dirs[static_cast<std::size_t>(k)] = {s * std::cos(phi), s * std::sin(phi), z};
  }
  return dirs;
}

double projected_area(std::span<const Vec3> x, std::span<const double> r, const Vec3& direction) {
  Workspace ws;
  return projected_area(x, r, direction, ws);
}

double mean_projected_area(std::span<const Vec3> x, std::span<const double> r, int n_directions) {
  const auto dirs = fibonacci_directions(n_directions);
  Workspace ws;
  double sum = 0.0;
  for (const Vec3& d : dirs) sum += projected_area(x, r, d, ws);
  return sum / static_cast<double>(dirs.size());
}

}  // namespace dustagg::metrics
