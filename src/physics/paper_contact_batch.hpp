#pragma once
// The paper contact model (paper_contact.hpp) evaluated for a batch of
// overlapping pairs in structure-of-arrays form, so that the square roots and
// divisions run in vector registers. Same arithmetic, operation for
// operation, as paper_contact() (which stays the reference kernel): with the
// project's -ffp-contract=off the results are the same bit for bit (the
// branches of paper_contact() become selects, which pick the same values).
//
// Layout: the batch is a sequence of chunks of `lanes` pairs; a chunk holds
// n_fields arrays of `lanes` doubles, field after field (entry l of field f
// at chunk[f * lanes + l]). One pointer and constant offsets address a whole
// chunk, so that filling and reading it needs no per-field pointers.
// Inputs per pair (i < j, n from i to j): the centre separation
// dx = x_j - x_i, the previous squared distance, the radii, dv = v_j - v_i and
// both angular velocities. Outputs: the force on i (the force on j is its
// negative), both torques. (The spring law's state: below.) Lanes are independent: unused lanes of the last
// chunk must hold a valid overlapping pair (e.g. a copy of another).
#include <cstddef>

#include "physics/contact_params.hpp"

namespace dustagg::contact_batch {

inline constexpr std::size_t lanes = 8;
enum Field : std::size_t {
  // inputs
  DX, DY, DZ,     // x_j - x_i [cm]
  D2P,            // squared centre distance at the previous step [cm^2]
  RI, RJ,         // radii [cm]
  DVX, DVY, DVZ,  // v_j - v_i [cm/s]
  WIX, WIY, WIZ,  // omega_i [rad/s]
  WJX, WJY, WJZ,  // omega_j [rad/s]
  n_inputs,
  // outputs
  FX = n_inputs, FY, FZ,  // force on i [dyn]
  TIX, TIY, TIZ,          // torque on i [dyn cm]
  TJX, TJY, TJZ,          // torque on j [dyn cm]
  n_fields
};
inline constexpr std::size_t chunk_size = n_fields * lanes;  // doubles per chunk

// Entry of pair c (counted over the whole batch) in field f.
inline constexpr std::size_t at(std::size_t c, Field f) {
  return c / lanes * chunk_size + f * lanes + c % lanes;
}

// The spring law's per-pair state, in a second array of chunks laid out the
// same way (so that the kinetic law's batch is what it was without it).
enum SpringField : std::size_t {
  XIX, XIY, XIZ,  // input: the stretch at the previous step [cm]
  W,              // input: 1/m_i + 1/m_j [1/g]
  n_spring_inputs,
  XNX = n_spring_inputs, XNY, XNZ,  // output: the new stretch [cm]
  n_spring_fields
};
inline constexpr std::size_t spring_chunk_size = n_spring_fields * lanes;
inline constexpr std::size_t at(std::size_t c, SpringField f) {
  return c / lanes * spring_chunk_size + f * lanes + c % lanes;
}

// Evaluates the n_chunks chunks at `batch` (all pairs overlapping); with the
// spring law also reads and writes the n_chunks chunks at `spring`.
void evaluate(const ContactParams& p, double* batch, std::size_t n_chunks, double* spring = nullptr);

}  // namespace dustagg::contact_batch
