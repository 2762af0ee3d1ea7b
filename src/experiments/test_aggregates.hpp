#pragma once
// Reproducible aggregates for benchmarks and validation studies:
//  - compact: the n sites of a face-centred cubic lattice nearest its centre,
//    touching spheres of one radius (filling factor ~0.6 for the ball);
//  - porous: ballistic particle-cluster aggregation (sequential sticking of
//    monomers), lognormal or constant radii (filling factor ~0.15).
// Both are shrunk about their centre by 1e-6 in length, so touching pairs
// overlap by 1e-6 (ri + rj), i.e. sit in the contact branch of the force law.
#include <cstddef>
#include <cstdint>

#include "state/monomer_radii.hpp"
#include "state/sphere_store.hpp"

namespace dustagg {

SphereStore compact_fcc_aggregate(std::size_t n, double radius, double density);
SphereStore porous_ballistic_aggregate(std::size_t n, const MonomerRadii& radii, double density, std::uint64_t seed);

}  // namespace dustagg
