#pragma once
// Van der Waals attraction between two Hamaker spheres (SPEC section 2).
// Pure functions of the surface gap h [cm], radii [cm] and Hamaker constant [erg].
//
//   F(h) = (A/6) 64 ri^3 rj^3 (h + ri + rj) / (d1^2 d2^2)        [dyn], attractive
//   d1 = h^2 + 2 h (ri + rj) = z^2 - (ri + rj)^2,  d2 = d1 + 4 ri rj = z^2 - (ri - rj)^2
//   U(h) = -(A/6) [2 ri rj / d1 + 2 ri rj / d2 + ln(d1 / d2)],   z = ri + rj + h   [erg]
// with F = dU/dh. The applied law uses h_eff = max(h, h_min): constant force at
// and inside contact, so the consistent potential continues U linearly below h_min.
// Validity: h > 0 for the bare formulas (they diverge at h = 0).
#include <algorithm>
#include <cmath>

namespace dustagg::vdw {

inline double force(double h, double ri, double rj, double hamaker) {
  const double s = ri + rj;
  const double d1 = h * (h + 2.0 * s);
  const double d2 = d1 + 4.0 * ri * rj;
  const double rr = ri * rj;
  return hamaker * (64.0 / 6.0) * rr * rr * rr * (h + s) / (d1 * d1 * d2 * d2);
}

inline double potential(double h, double ri, double rj, double hamaker) {
  const double s = ri + rj;
  const double d1 = h * (h + 2.0 * s);
  const double d2 = d1 + 4.0 * ri * rj;
  const double rr2 = 2.0 * ri * rj;
  // ln(d1/d2) = -log1p(4 ri rj / d1): the three terms cancel to O((r/h)^6) far
  // away, and log1p keeps that cancellation accurate.
  return -(hamaker / 6.0) * (rr2 / d1 + rr2 / d2 - std::log1p(2.0 * rr2 / d1));
}

// The force actually applied at surface gap `gap` (negative when overlapping).
inline double applied_force(double gap, double ri, double rj, double hamaker, double h_min) {
  return force(std::max(gap, h_min), ri, rj, hamaker);
}

// Potential consistent with applied_force: U(gap) above h_min, and
// U(h_min) - F(h_min) (h_min - gap) below it.
inline double applied_potential(double gap, double ri, double rj, double hamaker, double h_min) {
  if (gap >= h_min) return potential(gap, ri, rj, hamaker);
  return potential(h_min, ri, rj, hamaker) - force(h_min, ri, rj, hamaker) * (h_min - gap);
}

}  // namespace dustagg::vdw
