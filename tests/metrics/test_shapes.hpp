#pragma once
// Aggregates of known geometry for the metrics tests and benchmark. All are
// made of equal spheres of radius r (default 1) that touch their lattice
// neighbours (centre spacing 2r), and all are deterministic.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "core/vec3.hpp"

namespace dustagg::test_shapes {

struct Spheres {
  std::vector<Vec3> x;
  std::vector<double> r;
  void add(const Vec3& p, double radius = 1.0) {
    x.push_back(p);
    r.push_back(radius);
  }
};

// n spheres on the x axis, centres 0, 2r, 4r, ...
inline Spheres chain(int n, double r = 1.0) {
  Spheres s;
  for (int i = 0; i < n; ++i) s.add({2.0 * r * i, 0, 0}, r);
  return s;
}

// nx x ny square lattice in the z = 0 plane.
inline Spheres sheet(int nx, int ny, double r = 1.0) {
  Spheres s;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) s.add({2.0 * r * i, 2.0 * r * j, 0}, r);
  return s;
}

// n^3 simple-cubic block.
inline Spheres cubic_block(int n, double r = 1.0) {
  Spheres s;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) s.add({2.0 * r * i, 2.0 * r * j, 2.0 * r * k}, r);
  return s;
}

// Simple-cubic lattice points (spacing 2r, one at the origin) within
// distance R of the origin: a ball-shaped compact cluster.
inline Spheres lattice_ball(double R, double r = 1.0) {
  Spheres s;
  const int m = static_cast<int>(std::ceil(R / (2.0 * r)));
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int k = -m; k <= m; ++k) {
        const Vec3 p{2.0 * r * i, 2.0 * r * j, 2.0 * r * k};
        if (norm(p) <= R) s.add(p, r);
      }
  return s;
}

// Centre sphere and its 6 touching neighbours along +-x, +-y, +-z.
inline Spheres octahedron_with_centre(double r = 1.0) {
  Spheres s;
  s.add({0, 0, 0}, r);
  for (int k = 0; k < 3; ++k)
    for (double sign : {-1.0, 1.0}) {
      Vec3 p;
      p[k] = 2.0 * r * sign;
      s.add(p, r);
    }
  return s;
}

// 8 spheres at the corners of a cube of side 2r (each touches 3).
inline Spheres cube_of_8(double r = 1.0) {
  Spheres s;
  for (int i = 0; i < 8; ++i) s.add({(i & 1) ? r : -r, (i & 2) ? r : -r, (i & 4) ? r : -r}, r);
  return s;
}

// Ballistic particle-cluster aggregation (BPCA): each new sphere of radius r
// comes on a straight line from a random isotropic direction with a random
// impact parameter uniform over a disc that covers the cluster, and sticks
// where it first touches a sphere. Deterministic for a given seed.
// O(n^2): fine for the few thousand spheres the tests use.
inline Spheres ballistic_aggregate(int n, std::uint64_t seed, double r = 1.0) {
  Rng rng({seed, 0xB9CAu});
  Spheres s;
  s.add({0, 0, 0}, r);
  double reach = r;  // max |x_i| + r
  while (static_cast<int>(s.x.size()) < n) {
    Vec3 u{rng.normal(), rng.normal(), rng.normal()};
    u /= norm(u);
    const Vec3 h = std::abs(u.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    Vec3 e1 = cross(u, h);
    e1 /= norm(e1);
    const Vec3 e2 = cross(u, e1);
    const double bmax = reach + r;
    double b1, b2;
    do {
      b1 = rng.uniform(-1.0, 1.0);
      b2 = rng.uniform(-1.0, 1.0);
    } while (b1 * b1 + b2 * b2 > 1.0);
    const Vec3 o = bmax * b1 * e1 + bmax * b2 * e2 - (reach + 4.0 * r) * u;  // start outside, moving along +u
    double t_hit = INFINITY;
    for (std::size_t j = 0; j < s.x.size(); ++j) {
      const Vec3 w = s.x[j] - o;
      const double along = dot(w, u);
      const double perp2 = norm2(w) - along * along;
      const double contact = r + s.r[j];
      if (perp2 >= contact * contact) continue;
      const double t = along - std::sqrt(contact * contact - perp2);
      if (t < t_hit) t_hit = t;
    }
    if (!std::isfinite(t_hit)) continue;  // missed: try another trajectory
    const Vec3 p = o + t_hit * u;
    s.add(p, r);
    reach = std::max(reach, norm(p) + r);
  }
  return s;
}

// Uniformly random rotation (unit quaternion from four normals) applied as
// x -> R x + shift.
inline Spheres rotated(const Spheres& in, Rng& rng, const Vec3& shift) {
  double q[4];
  double n2 = 0.0;
  for (double& c : q) {
    c = rng.normal();
    n2 += c * c;
  }
  for (double& c : q) c /= std::sqrt(n2);
  const double w = q[0], a = q[1], b = q[2], c = q[3];
  const std::array<std::array<double, 3>, 3> R{{{1 - 2 * (b * b + c * c), 2 * (a * b - w * c), 2 * (a * c + w * b)},
                                                {2 * (a * b + w * c), 1 - 2 * (a * a + c * c), 2 * (b * c - w * a)},
                                                {2 * (a * c - w * b), 2 * (b * c + w * a), 1 - 2 * (a * a + b * b)}}};
  Spheres out = in;
  for (auto& p : out.x) {
    const Vec3 v = p;
    p = Vec3{R[0][0] * v.x + R[0][1] * v.y + R[0][2] * v.z, R[1][0] * v.x + R[1][1] * v.y + R[1][2] * v.z,
             R[2][0] * v.x + R[2][1] * v.y + R[2][2] * v.z} +
        shift;
  }
  return out;
}

}  // namespace dustagg::test_shapes
