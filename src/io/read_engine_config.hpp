#pragma once
// Reads the [material], [contact], [stiffness] and [engine] tables.
#include "integrator/engine_config.hpp"
#include "io/config.hpp"

namespace dustagg {

// Keys (defaults are the paper's, SPEC sections 2-3):
//   material.density [g/cm^3] = 2.25
//   contact.hamaker [erg] = 4.7e-12, contact.h_min [cm] = 5e-6,
//   contact.k_out_over_k_in = 0.4, contact.mu_s = 0.1, contact.mu_r = 1e-5,
//   contact.cohesion = true, contact.sliding = true, contact.rolling = true,
//   contact.k_in [g/s^2] (optional: fixes k_in instead of the stiffness rule)
//   stiffness.kappa = 3000, stiffness.dmax = 0.1, stiffness.v_floor [cm/s] = 1
//   engine.c = 0.01, engine.pair_search = "cutoff" | "exact",
//   engine.cutoff_gap [r_ref] = 9, engine.skin [r_ref] = 0.5,
//   r_ref = <r^3>^(1/3) of the spheres present
EngineConfig read_engine_config(Config& cfg);

}  // namespace dustagg
