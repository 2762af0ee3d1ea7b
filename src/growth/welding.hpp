#pragma once
// Welded fragments in growth (SPEC sections 4-5): which spheres form rigid
// bodies is stored only as SphereStore::body (the `body` column of aggregate
// files and checkpoints); the BodyStore a collision needs is rebuilt from it,
// so checkpoints and resumed runs need no per-body fields and stay exact.
#include <cstdint>

#include "rigid/body_store.hpp"
#include "state/sphere_store.hpp"

namespace dustagg {

// The smallest body id not used in s: 1 + the largest id present (0 if none).
std::int32_t next_body_id(const SphereStore& s);

// One rigid body per distinct id >= 0 of s.body (ascending ids), its members
// in index order, made with rigid::BodyStore::add: each body takes its
// members' total momentum and angular momentum (spins included), any other
// member motion is dropped, and the members' pos, vel and omega are rewritten
// from the body (positions change by roundoff only). s.body keeps its ids
// (BodyStore::add would renumber them 0, 1, ...; they are restored), so body
// j of the result is the j-th smallest id, not id j.
rigid::BodyStore rebuild_bodies(SphereStore& s);

}  // namespace dustagg
