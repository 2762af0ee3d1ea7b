// Engine::save_state / restore_state (integrator/engine.hpp): a run stopped,
// saved and restored into a new engine goes on bit for bit as the run that
// never stopped -- with the Verlet list's rebuilds, the far pairs' cached
// forces and (spring law) the contacts' stretches all carried over.
#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>
#include <vector>

#include "core/byte_stream.hpp"
#include "core/rng.hpp"
#include "experiments/test_aggregates.hpp"
#include "integrator/engine.hpp"
#include "integrator/engine_config.hpp"

namespace dustagg {
namespace {

template <class T>
bool bits_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// A porous aggregate of 30 lognormal monomers drifting at 60 cm/s (so that
// the list is rebuilt and the far forces are refreshed now and then) with
// random velocities of ~3 cm/s and spins on top (so that its contacts work).
SphereStore moving_aggregate() {
  SphereStore s = porous_ballistic_aggregate(30, MonomerRadii{}, 2.25, 4);
  Rng rng({77});
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.vel[i] = Vec3{60.0, 0.0, 0.0} + Vec3{rng.normal(), rng.normal(), rng.normal()} * 3.0;
    s.omega[i] = Vec3{rng.normal(), rng.normal(), rng.normal()} * 1e4;
  }
  return s;
}

EngineConfig config(SlidingLaw law) {
  EngineConfig c;
  c.contact.sliding_law = law;
  return c;
}

class EngineState : public testing::TestWithParam<SlidingLaw> {};

TEST_P(EngineState, ARestoredRunGoesOnBitForBitAsTheUnbrokenOne) {
  constexpr std::uint64_t half = 20000;
  SphereStore a = moving_aggregate();
  const EngineSettings es = resolve(config(GetParam()), a, 3.0);
  SphereStore b = a;
  Engine unbroken(a, es);
  unbroken.run(2 * half);

  Engine first(b, es);
  first.run(half);
  ByteWriter w;
  first.save_state(w);
  const std::uint64_t builds_at_save = first.list_builds(), refreshes_at_save = first.far_refreshes();

  // Without the carried-over state the run would differ: an engine that
  // starts afresh from the saved spheres alone (forces recomputed, list
  // rebuilt, stretches forgotten) does not reproduce the unbroken run.
  SphereStore d = b;
  Engine afresh(d, es);
  afresh.run(half);
  EXPECT_FALSE(bits_equal(d.pos, a.pos)) << "the test cannot tell a restored engine from a fresh one";

  SphereStore c = moving_aggregate();  // a fresh engine on the starting state, as a resumed job has
  Engine resumed(c, es);
  ByteReader r(w.bytes());
  resumed.restore_state(r);
  EXPECT_TRUE(r.at_end());
  EXPECT_EQ(resumed.steps(), half);
  EXPECT_EQ(resumed.list_builds(), builds_at_save);
  resumed.run(half);

  EXPECT_EQ(resumed.steps(), unbroken.steps());
  EXPECT_TRUE(bits_equal(c.pos, a.pos)) << "positions differ";
  EXPECT_TRUE(bits_equal(c.vel, a.vel)) << "velocities differ";
  EXPECT_TRUE(bits_equal(c.omega, a.omega)) << "spins differ";
  EXPECT_TRUE(bits_equal(c.force, a.force)) << "forces differ";
  EXPECT_EQ(resumed.contact_signature(), unbroken.contact_signature());
  EXPECT_EQ(resumed.list_builds(), unbroken.list_builds());
  EXPECT_EQ(resumed.far_refreshes(), unbroken.far_refreshes());
  // the test means something only if the carried-over state was in use on both sides of the break
  EXPECT_GT(builds_at_save, 1u);
  EXPECT_GT(unbroken.list_builds(), builds_at_save) << "no list rebuild after the break";
  EXPECT_GT(unbroken.far_refreshes(), refreshes_at_save) << "no far refresh after the break";
  EXPECT_LT(unbroken.far_refreshes(), unbroken.steps()) << "far forces refreshed every step: the cache is not tested";
  EXPECT_GT(unbroken.contacts(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Laws, EngineState, testing::Values(SlidingLaw::kinetic, SlidingLaw::spring),
                         [](const auto& info) { return info.param == SlidingLaw::kinetic ? "kinetic" : "spring"; });

TEST(EngineStateErrors, AStateOfAnotherRunIsRefused) {
  SphereStore a = moving_aggregate();
  const EngineSettings es = resolve(EngineConfig{}, a, 30.0);
  Engine e(a, es);
  e.run(10);
  ByteWriter w;
  e.save_state(w);

  SphereStore small = porous_ballistic_aggregate(20, MonomerRadii{}, 2.25, 4);
  Engine other(small, resolve(EngineConfig{}, small, 30.0));
  ByteReader r1(w.bytes());
  EXPECT_THROW(other.restore_state(r1), std::invalid_argument);

  EngineSettings slower = es;
  slower.dt *= 0.5;
  SphereStore same = moving_aggregate();
  Engine finer(same, slower);
  ByteReader r2(w.bytes());
  EXPECT_THROW(finer.restore_state(r2), std::invalid_argument);

  SphereStore again = moving_aggregate();
  Engine good(again, es);
  const std::string cut = w.bytes().substr(0, w.bytes().size() / 2);
  ByteReader r3(cut);
  EXPECT_THROW(good.restore_state(r3), std::runtime_error);
}

}  // namespace
}  // namespace dustagg
