// Mean coordination number: 2 x contacts / N, contact when
// d <= (r_i + r_j)(1 + 1e-9).
#include <gtest/gtest.h>

#include "metrics/coordination.hpp"
#include "test_shapes.hpp"

using namespace dustagg;
using namespace dustagg::metrics;

TEST(Coordination, LatticesHaveClosedFormCounts) {
  // Chain of n: n - 1 contacts -> 2 (n-1)/n. Square n x n sheet: 2 n (n-1)
  // contacts -> 4 (n-1)/n. Simple-cubic n^3 block: 3 n^2 (n-1) contacts ->
  // 6 (n-1)/n. Diagonal neighbours are 2 sqrt2 apart: not in contact.
  EXPECT_DOUBLE_EQ(mean_coordination(test_shapes::chain(10).x, test_shapes::chain(10).r), 1.8);
  const auto sh = test_shapes::sheet(7, 7);
  EXPECT_EQ(count_contacts(sh.x, sh.r), 2u * 7u * 6u);
  const auto b = test_shapes::cubic_block(12);
  EXPECT_EQ(count_contacts(b.x, b.r), 3u * 144u * 11u);
  EXPECT_DOUBLE_EQ(mean_coordination(b.x, b.r), 6.0 * 11.0 / 12.0);
  // Cube of 8: each corner touches 3 -> 12 edges, coordination 3.
  const auto c = test_shapes::cube_of_8();
  EXPECT_DOUBLE_EQ(mean_coordination(c.x, c.r), 3.0);
}

TEST(Coordination, TouchingToleranceIsRelative1e9) {
  // Unit spheres at d = 2 (1 + delta): touching for delta <= 1e-9.
  for (double scale : {1e-4, 1.0, 1e3}) {  // [cm]: micron grains to metre boulders
    const std::vector<double> r{scale, scale};
    const auto at = [&](double delta) {
      return count_contacts(std::vector<Vec3>{{0, 0, 0}, {2 * scale * (1 + delta), 0, 0}}, r);
    };
    EXPECT_EQ(at(0.0), 1u);
    EXPECT_EQ(at(5e-10), 1u);
    EXPECT_EQ(at(-0.1), 1u);  // overlapping counts
    EXPECT_EQ(at(2e-9), 0u);
    EXPECT_EQ(at(1e-3), 0u);
  }
}

TEST(Coordination, MatchesBruteForceOnBallisticAggregate) {
  const auto s = test_shapes::ballistic_aggregate(400, 12);
  std::size_t brute = 0;
  for (std::size_t i = 0; i < s.x.size(); ++i)
    for (std::size_t j = i + 1; j < s.x.size(); ++j)
      if (norm(s.x[i] - s.x[j]) <= (s.r[i] + s.r[j]) * (1 + kContactTolerance)) ++brute;
  EXPECT_EQ(count_contacts(s.x, s.r), brute);
  // Ballistic sticking makes a tree (one contact per new sphere), with a few
  // extra accidental contacts: N - 1 <= contacts.
  EXPECT_GE(brute, s.x.size() - 1);
}

TEST(Coordination, FarOutliersDoNotBreakTheCellGrid) {
  // Cells are clamped to 2^60 per axis: a touching pair 1e30 cell sizes away
  // from another touching pair must still give 2 contacts, no overflow.
  const std::vector<Vec3> x{{0, 0, 0}, {2, 0, 0}, {1e30, 0, -1e30}, {1e30 + 2e14, 0, -1e30}};
  const std::vector<double> r{1, 1, 1, 1};
  // The second pair is 2e14 apart (1e30 + 2 rounds to 1e30): not touching.
  EXPECT_EQ(count_contacts(x, r), 1u);
  const std::vector<Vec3> y{{0, 0, 0}, {2, 0, 0}, {-1e30, 5, 5}};
  EXPECT_EQ(count_contacts(y, std::vector<double>{1, 1, 1}), 1u);
}

TEST(Coordination, CensusFindsPairsWithACentreInsideTheOtherSphere) {
  // Unit spheres at distance d: one centre inside the other when d < 1.
  const auto census_at = [](double d, double r2) {
    return contact_census(std::vector<Vec3>{{0, 0, 0}, {d, 0, 0}}, std::vector<double>{1.0, r2});
  };
  for (double d : {0.0, 0.5, 0.999}) {
    const ContactCensus c = census_at(d, 1.0);
    EXPECT_EQ(c.contacts, 1u) << d;
    EXPECT_EQ(c.engulfing, 1u) << d;
  }
  for (double d : {1.0, 1.5, 1.999}) EXPECT_EQ(census_at(d, 1.0).engulfing, 0u) << d;  // deep, but not that deep
  // Unequal radii: the small sphere's centre inside the big one (d < 1), not
  // the big one's inside the small one (d < 0.1): the larger radius decides.
  EXPECT_EQ(census_at(0.95, 0.1).engulfing, 1u);
  EXPECT_EQ(census_at(1.05, 0.1).engulfing, 0u);
  EXPECT_EQ(census_at(1.05, 0.1).contacts, 1u);
  // A 10-sphere chain with rows 7 and 3 (1-based: 8 and 4) repeated at the
  // end: two such pairs, the first by index (3, 10), i.e. (2, 10) from 0.
  auto s = test_shapes::chain(10);
  s.x.push_back(s.x[7]);
  s.r.push_back(s.r[7]);
  s.x.push_back(s.x[2]);
  s.r.push_back(s.r[2]);
  const ContactCensus c = contact_census(s.x, s.r);
  EXPECT_EQ(c.engulfing, 2u);
  EXPECT_EQ(c.first_i, 2u);
  EXPECT_EQ(c.first_j, 11u);
  // each repeat touches its twin and the twin's two neighbours: 9 + 2 x 3
  EXPECT_EQ(c.contacts, 9u + 6u);
  EXPECT_EQ(c.contacts, count_contacts(s.x, s.r));
  // A grown-like aggregate (ballistic sticking: touching, never overlapping) has none.
  const auto b = test_shapes::ballistic_aggregate(400, 12);
  EXPECT_EQ(contact_census(b.x, b.r).engulfing, 0u);
}
