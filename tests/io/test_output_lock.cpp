// The lock on a growth's output (io/output_lock.hpp): held, it names its
// holder and refuses a second taker, in this process and in another; it goes
// with its OutputLock (the file removed) or with its process, however that
// ends (a SIGKILLed holder's file is taken over).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/host_name.hpp"
#include "io/output_lock.hpp"
#include "support/file_bytes.hpp"

namespace dustagg {
namespace {

namespace fs = std::filesystem;



fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("dustagg_lock_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string me() { return "host " + host_name() + ", pid " + std::to_string(::getpid()); }

TEST(OutputLock, AHeldLockNamesItsHolderRefusesASecondAndGoesWithIt) {
  const fs::path d = fresh_dir("held");
  const std::string out = (d / "a.txt").string();
  {
    const io::OutputLock lock(out);
    EXPECT_TRUE(lock.held());
    EXPECT_EQ(lock.path(), out + ".lock");
    EXPECT_EQ(testing::read_bytes(out + ".lock"), me() + "\n");
    try {
      const io::OutputLock second(out);  // a lock is of an open file, so one process can be refused too
      FAIL() << "a second lock on a held one was taken";
    } catch (const io::OutputBusy& e) {
      EXPECT_EQ(std::string(e.what()), out + ".lock is held by " + me());
    }
    const io::OutputLock other((d / "b.txt").string());  // another output is another lock
    EXPECT_TRUE(other.held());
  }
  EXPECT_FALSE(fs::exists(out + ".lock"));
  EXPECT_FALSE(fs::exists(d / "b.txt.lock"));
  const io::OutputLock again(out);
  EXPECT_TRUE(again.held());
  fs::remove_all(d);
}

// A file a killed holder left (unlocked, its name in it) is taken over.
TEST(OutputLock, ALockFileLeftUnlockedIsTakenOver) {
  const fs::path d = fresh_dir("left");
  const std::string out = (d / "a.txt").string();
  std::ofstream(out + ".lock") << "host elsewhere-with-a-long-name, pid 4000000\n";
  {
    const io::OutputLock lock(out);
    EXPECT_TRUE(lock.held());
    EXPECT_EQ(testing::read_bytes(out + ".lock"), me() + "\n");
  }
  EXPECT_FALSE(fs::exists(out + ".lock"));
  fs::remove_all(d);
}

TEST(OutputLock, AMissingDirectoryIsAnErrorNamingTheFile) {
  const fs::path d = fresh_dir("missing");
  const std::string out = (d / "no" / "a.txt").string();
  try {
    const io::OutputLock lock(out);
    FAIL() << "a lock was made in a missing directory";
  } catch (const io::OutputBusy&) {
    FAIL() << "a missing directory was taken for a held lock";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot make the lock file " + out + ".lock"), std::string::npos) << e.what();
  }
  fs::remove_all(d);
}

// Another process's lock refuses this one, naming that process; killed
// (SIGKILL: no destructor runs), its lock is gone and its file taken over.
TEST(OutputLock, AnotherProcessesLockRefusesThisOneUntilItIsKilled) {
  const fs::path d = fresh_dir("other");
  const std::string out = (d / "a.txt").string();
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(ready[0]);
    const io::OutputLock lock(out);
    const char c = lock.held() ? 'y' : 'n';
    if (::write(ready[1], &c, 1) != 1) _exit(2);
    for (;;) ::pause();
  }
  ::close(ready[1]);
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  ::close(ready[0]);
  ASSERT_EQ(c, 'y');
  std::optional<std::string> refused;
  try {
    const io::OutputLock lock(out);
  } catch (const io::OutputBusy& e) {
    refused = e.what();
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(refused.has_value()) << "the other process's lock did not refuse this one";
  EXPECT_EQ(*refused, out + ".lock is held by host " + host_name() + ", pid " + std::to_string(child));
  ASSERT_TRUE(fs::exists(out + ".lock"));  // left by the killed holder
  {
    const io::OutputLock lock(out);
    EXPECT_TRUE(lock.held());
    EXPECT_EQ(testing::read_bytes(out + ".lock"), me() + "\n");
  }
  fs::remove_all(d);
}

}  // namespace
}  // namespace dustagg
