// The collision in progress on disk (io/collision_snapshot_file.hpp): a crash
// at any point of a save leaves a pair that reads back whole, the old one or
// the new one. The two points between the save's renames are made by hand
// from two saves (the files each step leaves) and read.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "growth_test_support.hpp"
#include "io/collision_snapshot_file.hpp"

namespace dustagg {
namespace {

namespace fs = std::filesystem;

std::size_t entries(const growth_test::TempDir& d) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(d.path()), {}));
}

CollisionSnapshot snapshot(std::uint64_t steps, char fill) {
  CollisionSnapshot s;
  s.index = 3;
  s.attempt = 0;
  s.steps = steps;
  s.state = std::string(4096, fill);  // the same size, as two saves of one collision have
  return s;
}

std::optional<io::CollisionSnapshotFile> read(const std::string& path, std::string& why) {
  why.clear();
  return io::read_collision_snapshot(path, why);
}

TEST(CollisionSnapshotFile, ASavedPairReadsBackAndASecondReplacesIt) {
  growth_test::TempDir d("snapshot_file");
  const std::string p = d.file("k.txt.partial.collision");
  std::string why;
  EXPECT_FALSE(read(p, why)) << "nothing saved yet";
  EXPECT_EQ(why, "");
  io::write_collision_snapshot(p, snapshot(1000, 'a'), {{"note", "first"}});
  auto f = read(p, why);
  ASSERT_TRUE(f) << why;
  EXPECT_EQ(f->snapshot.steps, 1000u);
  EXPECT_EQ(f->snapshot.state, std::string(4096, 'a'));
  EXPECT_EQ(f->meta.at("note"), "first");
  io::write_collision_snapshot(p, snapshot(2000, 'b'), {{"note", "second"}});
  f = read(p, why);
  ASSERT_TRUE(f) << why;
  EXPECT_EQ(f->snapshot.steps, 2000u);
  EXPECT_EQ(f->snapshot.state, std::string(4096, 'b'));
  EXPECT_EQ(entries(d), 2u) << "a save left more than PATH and PATH.json";
  io::remove_collision_snapshot(p);
  EXPECT_EQ(entries(d), 0u);
}

// The files a save of "new" over "old" leaves after each of its steps.
struct Crash {
  growth_test::TempDir d{"snapshot_crash"};
  std::string p = d.file("k.txt.partial.collision");
  std::string new_json;
  Crash() {
    const std::string o = d.file("old"), n = d.file("new");
    io::write_collision_snapshot(o, snapshot(1000, 'a'), {});
    io::write_collision_snapshot(n, snapshot(2000, 'b'), {});
    fs::rename(o, p);
    fs::rename(o + ".json", p + ".json");
    new_json = n + ".json";
    fs::rename(n, io::next_collision_state(p));  // step 1: the new state beside the old
  }
};

TEST(CollisionSnapshotFile, ACrashAfterTheNewStateIsWrittenLeavesTheOldPair) {
  Crash c;
  std::string why;
  const auto f = read(c.p, why);
  ASSERT_TRUE(f) << why;
  EXPECT_EQ(f->snapshot.steps, 1000u);
  EXPECT_EQ(f->snapshot.state, std::string(4096, 'a'));
}

TEST(CollisionSnapshotFile, ACrashAfterTheNewJsonLeavesTheNewPair) {
  Crash c;
  fs::rename(c.new_json, c.p + ".json");  // step 2: the json that names the new state
  std::string why;
  const auto f = read(c.p, why);
  ASSERT_TRUE(f) << why << " (PATH is still the old state: the new one must be found beside it)";
  EXPECT_EQ(f->snapshot.steps, 2000u);
  EXPECT_EQ(f->snapshot.state, std::string(4096, 'b'));
  // and a save after that resume (a new collision state) leaves one whole pair
  io::write_collision_snapshot(c.p, snapshot(3000, 'c'), {});
  const auto g = read(c.p, why);
  ASSERT_TRUE(g) << why;
  EXPECT_EQ(g->snapshot.steps, 3000u);
  EXPECT_FALSE(fs::exists(io::next_collision_state(c.p)));
  io::remove_collision_snapshot(c.p);
  EXPECT_FALSE(fs::exists(c.p) || fs::exists(c.p + ".json"));
}

// A save after one that stopped between its steps 2 and 3 (a crash, or a
// rename that failed) first finishes that one, so that no point of it leaves
// the json naming a state that is gone: here its own step 2 fails (a
// directory where its json's temporary file goes) right after its step 1,
// which must not have written over the state the json names.
TEST(CollisionSnapshotFile, ASaveAfterOneStoppedBeforeItsLastRenameLeavesAWholePair) {
  Crash c;
  fs::rename(c.new_json, c.p + ".json");  // step 2 of the save of 'b': the json names the state beside PATH
  char host[256] = "host";
  if (gethostname(host, sizeof host) != 0) std::snprintf(host, sizeof host, "host");
  host[sizeof host - 1] = '\0';
  const fs::path blocker = c.p + ".json.tmp." + host + "." + std::to_string(getpid());  // io/atomic_file.hpp
  fs::create_directories(blocker / "x");
  EXPECT_THROW(io::write_collision_snapshot(c.p, snapshot(3000, 'c'), {}), std::runtime_error);
  fs::remove_all(blocker);
  std::string why;
  const auto f = read(c.p, why);
  ASSERT_TRUE(f) << why << " (the save of 'c' wrote its state over the one the json names)";
  EXPECT_EQ(f->snapshot.steps, 2000u);
  EXPECT_EQ(f->snapshot.state, std::string(4096, 'b'));
  // and the next save goes through
  io::write_collision_snapshot(c.p, snapshot(4000, 'd'), {});
  const auto g = read(c.p, why);
  ASSERT_TRUE(g) << why;
  EXPECT_EQ(g->snapshot.steps, 4000u);
  EXPECT_FALSE(fs::exists(io::next_collision_state(c.p)));
}

TEST(CollisionSnapshotFile, AStateNeitherFileHoldsIsRefusedWithTheReason) {
  Crash c;
  fs::remove(c.p);  // only the new state is left, under the old json
  std::string why;
  EXPECT_FALSE(read(c.p, why));
  EXPECT_NE(why.find("is not the state its json names"), std::string::npos) << why;
  EXPECT_NE(why.find(io::next_collision_state(c.p)), std::string::npos) << why;
  std::ofstream(c.p + ".json") << "{ not json";
  EXPECT_FALSE(read(c.p, why));
  EXPECT_NE(why.find("is not JSON"), std::string::npos) << why;
}

}  // namespace
}  // namespace dustagg
