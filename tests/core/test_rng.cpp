#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"

using dustagg::Rng;

TEST(Rng, SameKeysSameStreamDifferentKeysDifferentStream) {
  Rng a({1, 2, 3}), b({1, 2, 3}), c({1, 2, 4}), d({3, 2, 1});
  for (int k = 0; k < 100; ++k) {
    const auto va = a.next_u64();
    EXPECT_EQ(va, b.next_u64());
    EXPECT_NE(va, c.next_u64());
    EXPECT_NE(va, d.next_u64());
  }
}

TEST(Rng, UniformAndNormalMoments) {
  Rng r({42});
  const int n = 400000;
  double su = 0, su2 = 0, sn = 0, sn2 = 0, sn4 = 0;
  for (int k = 0; k < n; ++k) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    su2 += u * u;
    const double g = r.normal();
    sn += g;
    sn2 += g * g;
    sn4 += g * g * g * g;
  }
  // 5 standard errors
  EXPECT_NEAR(su / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(su2 / n, 1.0 / 3, 5 * std::sqrt(4.0 / 45 / n));
  EXPECT_NEAR(sn / n, 0.0, 5 * std::sqrt(1.0 / n));
  EXPECT_NEAR(sn2 / n, 1.0, 5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sn4 / n, 3.0, 5 * std::sqrt(96.0 / n));
}

// Golden values: the stream must never change silently, since every stored
// seed of every campaign depends on it. (Values printed by this implementation
// when it was written; a change here invalidates all stored seeds.)
TEST(Rng, GoldenStream) {
  Rng r({2026});
  EXPECT_EQ(r.next_u64(), 9804238785915358783ULL);
  EXPECT_EQ(r.next_u64(), 11639062989305107864ULL);
  EXPECT_EQ(r.next_u64(), 9675748930934473559ULL);
  Rng q({7, 1});
  EXPECT_DOUBLE_EQ(q.uniform(), 0.23421324123743181);
  EXPECT_DOUBLE_EQ(q.normal(), 1.9115864966305953);
}
