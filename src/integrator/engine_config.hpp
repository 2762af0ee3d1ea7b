#pragma once
// The user-level engine configuration, in units relative to the system, and
// its resolution into the absolute EngineSettings of one run (one collision):
// k_in from the stiffness rule at that collision's speed, dt from the
// reference rule, cutoff and skin scaled by r_ref = <r^3>^(1/3) of the spheres
// present (= r0 for the paper's lognormal monomers; robust to a rare large one).
#include <optional>

#include "integrator/engine.hpp"
#include "physics/contact_params.hpp"
#include "physics/stiffness.hpp"
#include "state/sphere_store.hpp"

namespace dustagg {

struct EngineConfig {
  double density = 2.25;             // monomer material density [g/cm^3] (graphite)
  ContactParams contact;             // k_in is replaced by the stiffness rule unless fixed_k_in is set
  std::optional<double> fixed_k_in;  // [g/s^2]
  StiffnessRule stiffness;
  double c = 0.01;                   // time-step factor of the reference rule [-]
  bool exact_pairs = false;          // all pairs, no cutoff (validation reference)
  double cutoff_gap = 9.0;           // vdW neglected beyond this surface gap [r_ref] (results/cutoff_study.md)
  double skin = 0.5;                 // Verlet skin [r_ref]
  double far_gap = 1.5;              // pairs beyond this gap (+ skin) are "far" [r_ref]; >= cutoff_gap: none
  double far_refresh = 3e-4;         // far forces recomputed after any sphere moves this much [r_ref]
};

void validate(const EngineConfig& e);

// <r^3>^(1/3) of the spheres [cm]
double reference_radius(const SphereStore& spheres);

// Settings for a run of `spheres` whose collision speed is `speed` [cm/s].
EngineSettings resolve(const EngineConfig& e, const SphereStore& spheres, double speed);

}  // namespace dustagg
