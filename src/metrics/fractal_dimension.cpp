#include "metrics/fractal_dimension.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace dustagg::metrics {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// Box indices are packed 21 bits per axis into one 64-bit key.
constexpr std::int64_t kMaxIndex = (std::int64_t{1} << 21) - 1;
}  // namespace

double least_squares_slope(std::span<const double> x, std::span<const double> y) {
  const std::size_t n = x.size();
  if (n < 2 || y.size() != n) return nan;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxx > 0.0 ? sxy / sxx : nan;
}

std::size_t occupied_boxes(std::span<const Vec3> x, std::span<const double> r, double eps, const Vec3& origin) {
  std::vector<std::uint64_t> keys;
  keys.reserve(x.size() * 8);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec3 c = x[i] - origin;
    const double ri = r[i];
    const double reach2 = ri * ri * (1.0 - 1e-9) * (1.0 - 1e-9);
    std::int64_t lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      lo[d] = static_cast<std::int64_t>(std::floor((c[d] - ri) / eps));
      hi[d] = static_cast<std::int64_t>(std::floor((c[d] + ri) / eps));
      if (lo[d] < 0 || hi[d] > kMaxIndex) throw std::range_error("occupied_boxes: grid too fine for 21-bit indices");
    }
    for (std::int64_t a = lo[0]; a <= hi[0]; ++a) {
      // Distance from the centre to box [a eps, (a+1) eps] along this axis.
      const double dx = std::max({0.0, a * eps - c.x, c.x - (a + 1) * eps});
      for (std::int64_t b = lo[1]; b <= hi[1]; ++b) {
        const double dy = std::max({0.0, b * eps - c.y, c.y - (b + 1) * eps});
        const double dxy = dx * dx + dy * dy;
        if (dxy >= reach2) continue;
        for (std::int64_t k = lo[2]; k <= hi[2]; ++k) {
          const double dz = std::max({0.0, k * eps - c.z, c.z - (k + 1) * eps});
          if (dxy + dz * dz < reach2)
            keys.push_back(static_cast<std::uint64_t>(a) | (static_cast<std::uint64_t>(b) << 21) |
                           (static_cast<std::uint64_t>(k) << 42));
        }
      }
    }
  }
  std::sort(keys.begin(), keys.end());
  return static_cast<std::size_t>(std::unique(keys.begin(), keys.end()) - keys.begin());
}

ScalingFit box_counting_dimension(std::span<const Vec3> x, std::span<const double> r,
                                  std::vector<std::string>& warnings) {
  ScalingFit fit;
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi = -lo;
  double r_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], x[i][d] - r[i]);
      hi[d] = std::max(hi[d], x[i][d] + r[i]);
    }
    r_min = std::min(r_min, r[i]);
  }
  const double L = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  if (!(L >= 8.0 * r_min)) {
    warnings.emplace_back("aggregate spans less than 8 smallest monomer radii: box-counting D_f is undefined (NaN)");
    fit.dimension = nan;
    return fit;
  }
  if (L / r_min > 1e6) {
    warnings.emplace_back("aggregate spans more than 1e6 smallest monomer radii: box-counting D_f not computed (NaN)");
    fit.dimension = nan;
    return fit;
  }
  std::vector<double> lx, ly;
  for (int k = 0;; ++k) {
    const double eps = L * std::pow(2.0, -0.5 * k);
    if (eps < r_min * (1.0 - 1e-12)) break;
    std::size_t best = std::numeric_limits<std::size_t>::max();
    for (int s = 0; s < 8; ++s) {
      // Origin one box below the low corner keeps every index >= 0.
      const Vec3 shift{(s & 1) ? 0.5 * eps : 0.0, (s & 2) ? 0.5 * eps : 0.0, (s & 4) ? 0.5 * eps : 0.0};
      const Vec3 origin = lo - Vec3{eps, eps, eps} + shift;
      best = std::min(best, occupied_boxes(x, r, eps, origin));
    }
    fit.scale.push_back(eps);
    fit.measure.push_back(static_cast<double>(best));
    lx.push_back(std::log(1.0 / eps));
    ly.push_back(std::log(static_cast<double>(best)));
  }
  fit.dimension = least_squares_slope(lx, ly);
  return fit;
}

ScalingFit mass_radius_dimension(std::span<const Vec3> x, std::span<const double> r, const Vec3& centre,
                                 std::vector<std::string>& warnings) {
  ScalingFit fit;
  const std::size_t n = x.size();
  std::vector<std::pair<double, double>> dw(n);  // (distance, r^3)
  double r_mean = 0.0, w_sum = 0.0, wd2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = r[i] * r[i] * r[i];
    const double d2 = norm2(x[i] - centre);
    dw[i] = {std::sqrt(d2), w};
    r_mean += r[i];
    w_sum += w;
    wd2 += w * d2;
  }
  r_mean /= static_cast<double>(n);
  const double R_lo = 4.0 * r_mean;
  const double R_hi = std::sqrt(wd2 / w_sum);
  if (!(R_hi >= 2.0 * R_lo)) {
    warnings.emplace_back("radius of gyration below 8 mean monomer radii: mass-radius D_f is undefined (NaN)");
    fit.dimension = nan;
    return fit;
  }
  std::sort(dw.begin(), dw.end());
  constexpr int kRadii = 12;
  std::vector<double> lx, ly;
  std::size_t j = 0;
  double m = 0.0;
  for (int k = 0; k < kRadii; ++k) {
    const double R = R_lo * std::pow(R_hi / R_lo, static_cast<double>(k) / (kRadii - 1));
    while (j < n && dw[j].first <= R) m += dw[j++].second;
    fit.scale.push_back(R);
    fit.measure.push_back(m);
    if (m > 0.0) {
      lx.push_back(std::log(R));
      ly.push_back(std::log(m));
    }
  }
  fit.dimension = lx.size() >= 3 ? least_squares_slope(lx, ly) : nan;
  if (std::isnan(fit.dimension))
    warnings.emplace_back("too few spheres near the centre of mass: mass-radius D_f is undefined (NaN)");
  return fit;
}

}  // namespace dustagg::metrics
