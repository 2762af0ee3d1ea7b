#pragma once
// The fragment library (SPEC section 5): K aggregates grown one monomer at a
// time, every stage kept, so that the snapshot at stage M (right after the
// aggregate reached M monomers) of any of them can be a projectile.
// Stage M of an aggregate holds its first M spheres as they were then.
#include <cstdint>
#include <string>
#include <vector>

#include "growth/projectile.hpp"

namespace dustagg {

struct LibraryAggregate {
  std::vector<Projectile> stages;  // stages[M - 1]: the aggregate of M monomers
};

struct FragmentLibrary {
  std::string source;  // where it was read from (for messages and metadata)
  std::vector<LibraryAggregate> aggregates;

  std::size_t max_stage() const;  // the largest M every aggregate has
  // A random aggregate's stage-M snapshot, uniformly rotated about its centre
  // of mass, velocities and spins carried over. Throws ConfigError if M is
  // larger than the library's size.
  Projectile draw(std::size_t m, Rng& rng) const;
};

}  // namespace dustagg
