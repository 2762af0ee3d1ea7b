#pragma once
// The two-sphere experiment behind `dustagg pair`: sphere 2 approaches sphere 1
// with relative speed v along +x and impact parameter b (along y), starting at
// surface gap g0, in the zero-momentum frame. It runs until the pair has
// bounced (out of contact, separating, and with positive relative normal
// energy including the vdW potential, so it cannot come back) or has stuck
// (in contact with relative normal speed below rest_tolerance * v for a
// window of rest_window contact periods), or until max_time.
//
// The restitution coefficient is the relative normal speed when the first
// contact ends divided by the one when it began (NaN if it never ended).
#include <cstdint>
#include <string>

#include "integrator/engine_config.hpp"

namespace dustagg {

// Two spheres need no neighbour list: the default pair run is exact.
inline EngineConfig exact_engine() {
  EngineConfig e;
  e.exact_pairs = true;
  return e;
}

struct PairSetup {
  double r1 = 1e-5;                 // [cm]
  double r2 = 1e-5;                 // [cm]
  double speed = 6.1;               // relative speed [cm/s]
  double impact_parameter = 0.0;    // [cm]
  double initial_gap = -1.0;        // [cm]; < 0: the smaller radius (as growth does)
  EngineConfig engine = exact_engine();  // contact model, stiffness rule, time step
  double max_time = -1.0;           // [s]; < 0: 5 g0 / speed + 1e-5 s
  double rest_tolerance = 1e-4;     // [-] of the impact speed
  double rest_window = 5.0;         // contact periods
};

enum class PairOutcome { stuck, bounced, undecided };
const char* to_string(PairOutcome o);

struct PairResult {
  PairOutcome outcome = PairOutcome::undecided;
  double restitution = 0.0;         // NaN when the first contact never ended
  double impact_normal_speed = 0.0; // relative normal speed when contact began [cm/s]
  double final_overlap = 0.0;       // [cm], <= 0 when apart
  double max_overlap = 0.0;         // [cm]
  double simulated_time = 0.0;      // [s]
  std::uint64_t steps = 0;
  std::uint32_t contacts_made = 0;  // number of contact episodes
  double dt = 0.0;                  // [s]
  double k_in = 0.0;                // [g/s^2]
  double energy_initial = 0.0;      // [erg]
  double energy_final = 0.0;        // [erg]
  double momentum_change = 0.0;     // |p_final - p_initial| [g cm/s]
  double momentum_scale = 0.0;      // m1 |v1| + m2 |v2| initially [g cm/s]
};

void validate(const PairSetup& s);
PairResult run_pair_collision(const PairSetup& setup);

}  // namespace dustagg
