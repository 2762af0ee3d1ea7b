#include "io/output_lock.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/host_name.hpp"

namespace dustagg::io {
namespace {

// What the holder wrote into the lock file ("host H, pid P"), or that it is unknown.
std::string holder_of(int fd) {
  char buf[300] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string s = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\0')) s.pop_back();
  return s.empty() ? "a process that has not named itself yet" : s;
}

bool same_file(int fd, const std::string& path) {
  struct stat a {}, b {};
  return ::fstat(fd, &a) == 0 && ::stat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

}  // namespace

OutputLock::OutputLock(const std::string& output) : path_(output + ".lock") {
  // A holder removes the file before it lets the lock go, so a lock won on
  // a file that is no longer at path_ is of a file gone: try again.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error("cannot make the lock file " + path_ + ": " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      if (e == EWOULDBLOCK) {
        const std::string holder = holder_of(fd);
        ::close(fd);
        throw OutputBusy(path_ + " is held by " + holder);
      }
      ::close(fd);
      static bool warned = false;  // once per process (a library locks each aggregate)
      if (!warned)
        std::fprintf(stderr,
                     "dustagg: warning: cannot lock %s (%s): this file system has no flock, so nothing stops two "
                     "runs from growing the same output at once\n",
                     path_.c_str(), std::strerror(e));
      warned = true;
      return;
    }
    if (!same_file(fd, path_)) {
      ::close(fd);
      continue;
    }
    const std::string me = "host " + host_name() + ", pid " + std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
      // the lock holds all the same; only the name of its holder is missing
    }
    fd_ = fd;
    return;
  }
  throw std::runtime_error("cannot lock " + path_ + ": it keeps being removed and made again by other processes");
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace dustagg::io
