#pragma once
// The paper contact model (paper_contact.hpp) evaluated for a batch of
// overlapping pairs in structure-of-arrays form, so that the square roots and
// divisions run in vector registers. Same arithmetic, operation for
// operation, as paper_contact() (which stays the reference kernel): with the
// project's -ffp-contract=off the results are the same bit for bit (the
// branches of paper_contact() become selects, which pick the same values).
//
// Inputs per pair c (i < j, n from i to j): the centre separation
// dx = x_j - x_i, the previous squared distance, the radii, dv = v_j - v_i and
// both angular velocities. Outputs: the force on i (the force on j is its
// negative) and both torques. All arrays hold at least n entries; lanes are
// independent, so a caller may pad n up to a multiple of the vector width
// with copies of a valid pair.
#include <cstddef>

#include "physics/contact_params.hpp"

namespace dustagg {

struct ContactBatch {
  // inputs
  const double *dx, *dy, *dz;     // x_j - x_i [cm]
  const double* d2_prev;          // squared centre distance at the previous step [cm^2]
  const double *ri, *rj;          // radii [cm]
  const double *dvx, *dvy, *dvz;  // v_j - v_i [cm/s]
  const double *wix, *wiy, *wiz;  // omega_i [rad/s]
  const double *wjx, *wjy, *wjz;  // omega_j [rad/s]
  // outputs
  double *fx, *fy, *fz;           // force on i [dyn]
  double *tix, *tiy, *tiz;        // torque on i [dyn cm]
  double *tjx, *tjy, *tjz;        // torque on j [dyn cm]
};

// Evaluates pairs [0, n) of the batch (all overlapping).
void paper_contact_batch(const ContactParams& p, const ContactBatch& b, std::size_t n);

}  // namespace dustagg
