// Sequential-sticking geometry (growth/ballistic_sticking.hpp): first touch
// along a straight line, redraw on a miss, exact touching placement.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "growth/aim.hpp"
#include "growth/ballistic_sticking.hpp"

namespace dustagg {
namespace {

TEST(StickingGeometry, RayTouchHeadOnGrazingMissBehind) {
  const Vec3 u{1, 0, 0};
  // head-on: centres 10 apart, touching at distance 2 -> travel 8
  auto t = ray_touch({-10, 0, 0}, u, 1.0, {0, 0, 0}, 1.0);
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 8.0);
  // offset b: touch when (10 - t)^2 + b^2 = 4
  t = ray_touch({-10, 1.2, 0}, u, 1.0, {0, 0, 0}, 1.0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 10 - std::sqrt(4 - 1.44), 1e-14);
  // unequal radii
  t = ray_touch({-10, 0, 0.5}, u, 0.3, {0, 0, 0}, 2.0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 10 - std::sqrt(2.3 * 2.3 - 0.25), 1e-14);
  // grazing exactly at the sum of radii: touches at closest approach
  t = ray_touch({-10, 2.0, 0}, u, 1.0, {0, 0, 0}, 1.0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 10.0, 1e-6);
  // miss
  EXPECT_FALSE(ray_touch({-10, 2.0001, 0}, u, 1.0, {0, 0, 0}, 1.0));
  // target behind the start
  EXPECT_FALSE(ray_touch({10, 0, 0}, u, 1.0, {0, 0, 0}, 1.0));
  // already overlapping is not a forward touch
  EXPECT_FALSE(ray_touch({-1, 0, 0}, u, 1.0, {0, 0, 0}, 1.0));
}

TEST(StickingGeometry, FirstTouchIsTheEarliestOverAllPairs) {
  const std::vector<Vec3> target{{0, 0, 0}, {-3, 0.5, 0}, {5, 0, 0}};
  const std::vector<double> tr{1, 1, 1};
  const std::vector<Vec3> proj{{-20, 0, 0}, {-21, 1.9, 0}};
  const std::vector<double> pr{1, 1};
  const auto t = first_touch(target, tr, proj, pr, {1, 0, 0});
  ASSERT_TRUE(t);
  // candidates: sphere 0 -> target 1 at 17 - sqrt(4 - 0.25); sphere 1 -> target 1 at 18 - sqrt(4 - 1.96)
  const double a = 17 - std::sqrt(3.75), b = 18 - std::sqrt(4 - 1.4 * 1.4);
  EXPECT_NEAR(*t, std::min(a, b), 1e-12);
  EXPECT_FALSE(first_touch(target, tr, {{-20, 5, 0}}, {1.0}, {1, 0, 0}));
}

// Replays the stream with an independent line-distance test: stick_projectile
// must redraw exactly the aims that miss, count them, and place the projectile
// on the line of the first aim that hits, exactly touching, without overlap.
void check_sticking(const std::vector<Vec3>& target, const std::vector<double>& tr, const std::vector<Vec3>& proj_rel,
                    const std::vector<double>& pr, std::uint64_t seed, std::uint32_t& total_misses) {
  Vec3 cm{};
  double vol = 0;
  for (std::size_t i = 0; i < target.size(); ++i) {
    cm += tr[i] * tr[i] * tr[i] * target[i];
    vol += tr[i] * tr[i] * tr[i];
  }
  cm /= vol;
  double r_t = 0;
  for (const auto& x : target) r_t = std::max(r_t, norm(x - cm));

  Rng replay({seed});
  std::uint32_t expected_misses = 0;
  Aim hit_aim;
  for (;;) {
    const Aim aim = random_aim(replay, r_t);
    bool hit = false;
    for (std::size_t k = 0; k < proj_rel.size(); ++k)
      for (std::size_t i = 0; i < target.size(); ++i) {
        const Vec3 w = target[i] - (cm + aim.offset + proj_rel[k]);
        if (norm(w - dot(w, aim.direction) * aim.direction) < tr[i] + pr[k]) hit = true;
      }
    if (hit) {
      hit_aim = aim;
      break;
    }
    ++expected_misses;
  }

  Rng rng({seed});
  const StickResult res = stick_projectile(target, tr, proj_rel, pr, rng);
  EXPECT_EQ(res.misses, expected_misses) << "seed " << seed;
  total_misses += res.misses;
  ASSERT_EQ(res.positions.size(), proj_rel.size());
  // rigid translation along the aim line: pos_k - proj_rel_k is one point on cm + offset + s u
  const Vec3 shift = res.positions[0] - proj_rel[0];
  const Vec3 along = shift - (cm + hit_aim.offset);
  EXPECT_LT(norm(along - dot(along, hit_aim.direction) * hit_aim.direction), 1e-12 * r_t + 1e-15)
      << "not on the aim line";
  for (std::size_t k = 1; k < proj_rel.size(); ++k)
    EXPECT_LT(norm(res.positions[k] - proj_rel[k] - shift), 1e-12 * (r_t + 1)) << "projectile not moved rigidly";
  // exact touch: smallest relative gap ~0, never negative beyond rounding
  double min_gap = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < proj_rel.size(); ++k)
    for (std::size_t i = 0; i < target.size(); ++i) {
      const double s = tr[i] + pr[k];
      const double gap = (norm(res.positions[k] - target[i]) - s) / s;
      EXPECT_GT(gap, -1e-12) << "overlap " << gap;
      min_gap = std::min(min_gap, gap);
    }
  EXPECT_LT(std::abs(min_gap), 1e-12) << "smallest gap " << min_gap << " is not a touch";
}

TEST(StickingGeometry, SparseTargetMissesAreRedrawnAndTheHitIsAnExactTouch) {
  // two spheres 20 radii apart: the square +-10 r is mostly empty
  const std::vector<Vec3> target{{-10e-5, 0, 0}, {10e-5, 0, 0}};
  const std::vector<double> tr{1e-5, 1e-5};
  std::uint32_t misses = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) check_sticking(target, tr, {{0, 0, 0}}, {1e-5}, seed, misses);
  EXPECT_GT(misses, 30u) << "a sparse target is hit nearly every time: misses not redrawn";
}

TEST(StickingGeometry, FragmentProjectileTouchesExactly) {
  // a compact-ish target and a 3-sphere fragment, lognormal-like radii
  const std::vector<Vec3> target{{0, 0, 0}, {1.9e-5, 0, 0}, {0.9e-5, 1.6e-5, 0}, {0.9e-5, 0.6e-5, 1.5e-5}};
  const std::vector<double> tr{1e-5, 0.95e-5, 0.9e-5, 0.85e-5};
  const std::vector<Vec3> frag{{-1.0e-5, 0, 0}, {1.0e-5, 0, 0}, {0, 1.7e-5, 0.2e-5}};
  const std::vector<double> fr{1e-5, 1e-5, 0.9e-5};
  std::uint32_t misses = 0;
  for (std::uint64_t seed = 100; seed < 140; ++seed) check_sticking(target, tr, frag, fr, seed, misses);
}

TEST(StickingGeometry, GivesUpAfterTheRedrawLimit) {
  // a target whose shadow is tiny compared with the square: radius 1e-9 at +-1
  const std::vector<Vec3> target{{-1, 0, 0}, {1, 0, 0}};
  const std::vector<double> tr{1e-9, 1e-9};
  Rng rng({1});
  EXPECT_THROW(stick_projectile(target, tr, {{0, 0, 0}}, {1e-9}, rng, 50), RuntimeFailure);
}

}  // namespace
}  // namespace dustagg
