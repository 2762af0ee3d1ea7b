#pragma once
// A rigid body's template: mass, centre of mass, inertia tensor, principal
// frame and the body-frame positions of its member spheres (SPEC section 4).
//
//   M     = sum m_i                                              [g]
//   X     = sum m_i x_i / M                                      [cm]
//   I     = sum m_i (|d_i|^2 1 - d_i d_i^T) + 0.4 m_i r_i^2 1,   d_i = x_i - X   [g cm^2]
//   I     = R diag(I1, I2, I3) R^T,  I1 <= I2 <= I3 (Eigen's ascending order)
//   r_b,i = R^T d_i   (body frame = principal frame, origin at X)
//
// R's columns are the principal axes in the inertial frame; the orientation
// quaternion q has to_matrix(q) = R, so rotate(q, r_b,i) = d_i.
//
// Frame conventions (deterministic for a given input):
// - right-handed: axis 3 = axis 1 x axis 2;
// - sign of a non-degenerate axis: its largest-magnitude component (first on
//   ties) is positive;
// - moments closer than 1e-12 I3 are degenerate and are set to their mean
//   (a dimer is then an exact symmetric top, a single sphere or a regular
//   tetrahedron exactly isotropic). For a degenerate pair, the first axis of
//   the pair is the inertial basis vector (x, y, z: the one most nearly in the
//   degenerate plane, first on ties) projected into that plane; for a triple,
//   R = 1 (q = identity).
// - q has w >= 0.
// Degenerate inputs work: one sphere (isotropic, q = 1, offset 0); collinear
// spheres (I1 = self terms only, I2 = I3).
//
// Limits: spheres are assumed not to overlap (overlap volume counts twice);
// a near-degenerate pair closer than 1e-12 I3 is treated as exactly
// degenerate (error in the inertia of that order).
#include <array>
#include <span>
#include <vector>

#include "core/mat3.hpp"
#include "core/quaternion.hpp"
#include "core/vec3.hpp"

namespace dustagg::rigid {

struct BodyTemplate {
  double mass = 0.0;            // M [g]
  Vec3 centre_of_mass;          // X, inertial frame [cm]
  Mat3 inertia_tensor;          // I about X, inertial frame [g cm^2]
  Vec3 moments;                 // principal moments (I1, I2, I3), I1 <= I2 <= I3 [g cm^2]
  std::array<Vec3, 3> axes{};   // principal axes in the inertial frame (columns of R)
  Quat orientation;             // body -> inertial: rotate(q, e_k) = axes[k]
  std::vector<Vec3> offsets;    // r_b,i: sphere centres relative to X, body frame [cm]
};

// From sphere centres [cm], radii [cm] and masses [g]. Throws
// std::invalid_argument for empty input, mismatched sizes, non-finite
// positions, or radii / masses that are not finite and > 0.
BodyTemplate make_body_template_from_masses(std::span<const Vec3> x, std::span<const double> r,
                                            std::span<const double> m);

// Homogeneous spheres of one density [g/cm^3] (m_i = 4/3 pi rho r_i^3).
BodyTemplate make_body_template(std::span<const Vec3> x, std::span<const double> r, double density);

}  // namespace dustagg::rigid
