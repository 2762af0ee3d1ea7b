// first_difference: the key path and the two values where two configurations
// first differ (what `grow --resume` names when a checkpoint does not match).
#include <gtest/gtest.h>

#include <string>

#include "io/json_util.hpp"

namespace dustagg {
namespace {

const nlohmann::json base = nlohmann::json::parse(R"({"growth": {"N": 10, "seed": 1}, "engine": {"c": 0.01}})");

void expect_difference(const nlohmann::json& a, const nlohmann::json& b, const std::string& path,
                       const std::string& va, const std::string& vb) {
  const auto d = first_difference(a, b);
  ASSERT_TRUE(d.has_value()) << a << " vs " << b;
  EXPECT_EQ(d->path, path);
  EXPECT_EQ(d->a, va);
  EXPECT_EQ(d->b, vb);
}

TEST(FirstDifference, EqualValuesHaveNone) {
  EXPECT_FALSE(first_difference(base, base).has_value());
  EXPECT_FALSE(first_difference(nlohmann::json(3), nlohmann::json(3)).has_value());
}

TEST(FirstDifference, NamesTheNestedKeyAndBothValues) {
  nlohmann::json b = base;
  b["growth"]["seed"] = 2;
  expect_difference(base, b, "growth.seed", "1", "2");
}

TEST(FirstDifference, AMissingKeyIsAbsentOnEitherSide) {
  nlohmann::json b = base;
  b["contact"]["sliding_law"] = "kinetic";  // a table that the first side lacks
  expect_difference(base, b, "contact", "absent", R"({"sliding_law":"kinetic"})");
  expect_difference(b, base, "contact", R"({"sliding_law":"kinetic"})", "absent");
  b = base;
  b["engine"].erase("c");  // a key within a table
  expect_difference(base, b, "engine.c", "0.01", "absent");
}

TEST(FirstDifference, ValuesOfDifferentKindsOrAtTheTop) {
  nlohmann::json b = base;
  b["engine"]["c"] = "0.01";  // a string, not the number
  expect_difference(base, b, "engine.c", "0.01", R"("0.01")");
  expect_difference(nlohmann::json(1), nlohmann::json(2), "", "1", "2");
}

}  // namespace
}  // namespace dustagg
