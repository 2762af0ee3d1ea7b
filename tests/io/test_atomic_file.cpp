// Atomic file writes (io/atomic_file.hpp): the file is always whole, no
// temporary file is left (a killed writer's is removed by the next write),
// and processes writing the same path at once (array tasks on one library
// directory) neither fail nor mix their contents.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "support/file_bytes.hpp"

namespace dustagg {
namespace {

namespace fs = std::filesystem;

struct Dir {
  fs::path path = fs::temp_directory_path() / ("dustagg_atomic_" + std::to_string(::getpid()));
  Dir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Dir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::size_t entries() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(path), {})); }
};

TEST(AtomicFile, WritesAndReplacesLeavingNoTemporaryFile) {
  Dir d;
  const std::string f = (d.path / "a.json").string();
  io::write_file_atomically(f, "first\n");
  EXPECT_EQ(testing::read_bytes(f), "first\n");
  io::write_file_atomically(f, "second, longer\n");
  EXPECT_EQ(testing::read_bytes(f), "second, longer\n");
  EXPECT_EQ(d.entries(), 1u) << "a temporary file was left";
}

// Files that belong together are all written, or (a failure before any
// rename) none, and no temporary file survives either way.
TEST(AtomicFile, FilesThatBelongTogetherAreWrittenTogetherOrNotAtAll) {
  Dir d;
  const std::string a = (d.path / "state.txt").string(), b = (d.path / "state.txt.json").string();
  io::write_files_atomically({{a, "state 1\n"}, {b, "{\"stage\": 1}\n"}});
  EXPECT_EQ(testing::read_bytes(a), "state 1\n");
  EXPECT_EQ(testing::read_bytes(b), "{\"stage\": 1}\n");
  EXPECT_EQ(d.entries(), 2u) << "a temporary file was left";
  // the second file's directory does not exist: nothing is renamed, the first is kept as it was
  const std::string bad = (d.path / "missing" / "x.json").string();
  try {
    io::write_files_atomically({{a, "state 2\n"}, {bad, "{}\n"}});
    FAIL() << "writing into a missing directory succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_EQ(testing::read_bytes(a), "state 1\n") << "a file of a failed set was replaced";
  EXPECT_EQ(d.entries(), 2u) << "a temporary file of a failed set was left";
}

std::string this_host() {
  char host[256] = "host";
  if (::gethostname(host, sizeof host) != 0) return "host";
  host[sizeof host - 1] = '\0';
  return host;
}

// The PID of a process that has ended and been reaped (free again, and not
// taken by another process in the microseconds of a test, pid_max permitting).
pid_t ended_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

// A writer killed in the middle of a write leaves PATH.tmp.HOST.PID. The next
// write of PATH removes it if that PID has ended on this host and the file is
// over an hour old; it keeps the file of a living PID (a writer at work), a
// recent one (a writer this process may not see), another host's (a task on
// another node of a shared directory), another path's, and a name that only
// looks like one.
TEST(AtomicFile, ANextWriteRemovesTheTemporaryFileOfAKilledWriter) {
  Dir d;
  const std::string f = (d.path / "a.json").string();
  const std::string host = this_host();
  const std::string dead = f + ".tmp." + host + "." + std::to_string(ended_pid());
  const std::string living = f + ".tmp." + host + "." + std::to_string(::getppid());
  const std::string other_host = f + ".tmp." + host + "x." + std::to_string(ended_pid());
  const std::string other_path = (d.path / "b.json").string() + ".tmp." + host + "." + std::to_string(ended_pid());
  const std::string not_a_pid = f + ".tmp." + host + ".12ab";
  const std::string recent = f + ".tmp." + host + "." + std::to_string(ended_pid());
  const auto two_hours_ago = fs::file_time_type::clock::now() - std::chrono::hours(2);
  for (const auto& p : {dead, living, other_host, other_path, not_a_pid}) {
    std::ofstream(p) << "half";
    fs::last_write_time(p, two_hours_ago);
  }
  std::ofstream(recent) << "half";
  io::write_file_atomically(f, "whole\n");
  EXPECT_EQ(testing::read_bytes(f), "whole\n");
  EXPECT_FALSE(fs::exists(dead)) << "the killed writer's temporary file was left";
  for (const auto& p : {living, other_host, other_path, not_a_pid, recent})
    EXPECT_TRUE(fs::exists(p)) << p << " was removed";
  EXPECT_EQ(d.entries(), 6u);
  // a set of files written together (one scan of their directory) removes each one's leftovers
  io::write_files_atomically({{f, "whole\n"}, {(d.path / "b.json").string(), "{}\n"}});
  EXPECT_FALSE(fs::exists(other_path)) << "b.json's killed writer's temporary file was left";
  EXPECT_EQ(d.entries(), 6u);
}

// Four processes write the same path 50 times each, each its own 256 KiB
// pattern: every write must succeed and the file must end as one whole
// pattern. With one shared temporary name, writers truncate and rename each
// other's temporary file (rename then fails, or a mixed file is renamed in).
TEST(AtomicFile, ConcurrentWritersOfOnePathNeitherFailNorMix) {
  Dir d;
  const std::string f = (d.path / "library.json").string();
  const int writers = 4;
  std::vector<std::string> content;
  for (int w = 0; w < writers; ++w) content.emplace_back(std::size_t{256} << 10, static_cast<char>('a' + w));
  std::vector<pid_t> pids;
  for (int w = 0; w < writers; ++w) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      int rc = 0;
      try {
        for (int i = 0; i < 50; ++i) io::write_file_atomically(f, content[w]);
      } catch (...) {
        rc = 1;
      }
      ::_exit(rc);
    }
    pids.push_back(pid);
  }
  for (const pid_t pid : pids) {
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a writer failed";
  }
  const std::string got = testing::read_bytes(f);
  bool whole = false;
  for (const auto& c : content) whole = whole || got == c;
  EXPECT_TRUE(whole) << "the file is not one writer's content (" << got.size() << " bytes)";
  EXPECT_EQ(d.entries(), 1u) << "a temporary file was left";
}

}  // namespace
}  // namespace dustagg
