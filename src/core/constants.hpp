#pragma once
// Physical and mathematical constants. Units are cgs throughout dustagg:
// lengths [cm], masses [g], times [s], energies [erg], forces [dyn].

namespace dustagg::constants {

inline constexpr double pi = 3.14159265358979323846;
inline constexpr double k_boltzmann = 1.380649e-16;  // [erg/K] (exact, SI 2019)

}  // namespace dustagg::constants
