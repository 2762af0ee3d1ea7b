#pragma once
// Helpers shared by the growth tests: temporary directories, exact
// comparison of sphere stores, pair-distance checks and small in-memory
// fragment libraries.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "growth/fragment_library.hpp"
#include "growth/grow.hpp"
#include "state/sphere_store.hpp"
#include "support/file_bytes.hpp"

namespace dustagg::growth_test {

// A fresh directory under the system temporary directory, removed on destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("dustagg_growth_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

using testing::read_bytes;

template <class T>
bool bits_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Bit-for-bit equality of everything that describes the physical state.
inline ::testing::AssertionResult stores_identical(const SphereStore& a, const SphereStore& b) {
  if (a.size() != b.size())
    return ::testing::AssertionFailure() << "sizes differ: " << a.size() << " vs " << b.size();
  if (!bits_equal(a.pos, b.pos)) return ::testing::AssertionFailure() << "positions differ";
  if (!bits_equal(a.vel, b.vel)) return ::testing::AssertionFailure() << "velocities differ";
  if (!bits_equal(a.omega, b.omega)) return ::testing::AssertionFailure() << "angular velocities differ";
  if (!bits_equal(a.radius, b.radius)) return ::testing::AssertionFailure() << "radii differ";
  if (!bits_equal(a.mass, b.mass)) return ::testing::AssertionFailure() << "masses differ";
  if (!bits_equal(a.body, b.body)) return ::testing::AssertionFailure() << "body ids differ";
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult records_identical(const std::vector<CollisionRecord>& a,
                                                    const std::vector<CollisionRecord>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << "record counts differ";
  for (std::size_t k = 0; k < a.size(); ++k) {
    const CollisionRecord &x = a[k], &y = b[k];
    const bool same = x.index == y.index && std::memcmp(&x.speed, &y.speed, sizeof(double)) == 0 &&
                      std::memcmp(&x.offset, &y.offset, sizeof(double)) == 0 &&
                      std::memcmp(&x.target_radius, &y.target_radius, sizeof(double)) == 0 &&
                      std::memcmp(&x.simulated_time, &y.simulated_time, sizeof(double)) == 0 &&
                      x.steps == y.steps && x.retries == y.retries && x.misses == y.misses &&
                      x.contacts == y.contacts && x.settled == y.settled &&
                      std::memcmp(&x.dt, &y.dt, sizeof(double)) == 0;
    if (!same) return ::testing::AssertionFailure() << "record " << k << " differs";
  }
  return ::testing::AssertionSuccess();
}

// min over pairs of d / (ri + rj).
inline double min_distance_ratio(const SphereStore& s) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j)
      best = std::min(best, norm(s.pos[j] - s.pos[i]) / (s.radius[i] + s.radius[j]));
  return best;
}

// Grows `count` aggregates of `size` monomers (seeds seed, seed + 1, ...) and
// keeps every stage, exactly as `dustagg library` does.
inline FragmentLibrary make_library(std::size_t count, std::uint32_t size, std::uint64_t seed, GrowthMode mode,
                                    const EngineConfig& engine = {}, const CollisionSettings& coll = {}) {
  FragmentLibrary lib;
  lib.source = "<in-memory test library>";
  for (std::size_t k = 0; k < count; ++k) {
    GrowthPlan plan = make_plan(size, 1, std::nullopt);
    plan.seed = seed + k;
    plan.mode = mode;
    LibraryAggregate agg;
    GrowthCallbacks cb;
    cb.on_stage = [&](const GrowthState& st) { agg.stages.push_back(stage_projectile(st.aggregate)); };
    grow(plan, engine, coll, cb);
    lib.aggregates.push_back(std::move(agg));
  }
  return lib;
}

}  // namespace dustagg::growth_test
