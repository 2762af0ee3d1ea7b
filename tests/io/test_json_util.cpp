// first_difference: the key path and the two values where two configurations
// first differ (what `grow --resume` names when a checkpoint does not match).
#include <gtest/gtest.h>

#include "io/json_util.hpp"

namespace dustagg {
namespace {

const nlohmann::json base = nlohmann::json::parse(R"({"growth": {"N": 10, "seed": 1}, "engine": {"c": 0.01}})");

TEST(FirstDifference, EqualValuesHaveNone) {
  EXPECT_FALSE(first_difference(base, base).has_value());
  EXPECT_FALSE(first_difference(nlohmann::json(3), nlohmann::json(3)).has_value());
}

TEST(FirstDifference, NamesTheNestedKeyAndBothValues) {
  nlohmann::json b = base;
  b["growth"]["seed"] = 2;
  const auto d = first_difference(base, b);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->path, "growth.seed");
  EXPECT_EQ(d->a, "1");
  EXPECT_EQ(d->b, "2");
}

TEST(FirstDifference, AMissingKeyIsAbsentOnEitherSide) {
  nlohmann::json b = base;
  b["contact"]["sliding_law"] = "kinetic";  // a key that the first side lacks
  auto d = first_difference(base, b);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->path, "contact");
  EXPECT_EQ(d->a, "absent");
  EXPECT_EQ(d->b, R"({"sliding_law":"kinetic"})");
  d = first_difference(b, base);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->path, "contact");
  EXPECT_EQ(d->b, "absent");
  b = base;
  b["engine"].erase("c");
  d = first_difference(base, b);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->path, "engine.c");
  EXPECT_EQ(d->a, "0.01");
  EXPECT_EQ(d->b, "absent");
}

TEST(FirstDifference, ValuesOfDifferentKindsOrAtTheTop) {
  nlohmann::json b = base;
  b["engine"]["c"] = "0.01";  // a string, not the number
  auto d = first_difference(base, b);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->path, "engine.c");
  EXPECT_EQ(d->b, R"("0.01")");
  d = first_difference(nlohmann::json(1), nlohmann::json(2));
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->path, "");
  EXPECT_EQ(d->a, "1");
  EXPECT_EQ(d->b, "2");
}

}  // namespace
}  // namespace dustagg
