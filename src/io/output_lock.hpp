#pragma once
// A lock on a growth's output. While a process grows OUT (and writes its
// checkpoint) it holds an advisory lock (flock) on OUT.lock, which names it
// (host and pid); a second process that would grow the same OUT -- the same
// batch task submitted twice, a re-queued task whose first copy still runs --
// is refused, instead of both writing one checkpoint. The kernel releases the
// lock when its process ends however it ends (SIGKILL, a crash), and the file
// such a process leaves is taken over by the next run; the OutputLock removes
// the file when it goes. Where the file system has no flock (Lustre mounted
// without it) nothing is locked, and a warning says so.
#include <stdexcept>
#include <string>

namespace dustagg::io {

// Another process holds the lock; what() names the file and the holder.
struct OutputBusy : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class OutputLock {
 public:
  // Locks OUTPUT.lock (made if missing; OUTPUT's directory must exist):
  // OutputBusy if another process holds it, std::runtime_error if it cannot
  // be made.
  explicit OutputLock(const std::string& output);
  ~OutputLock();  // removes the file, then lets the lock go
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  const std::string& path() const { return path_; }
  bool held() const { return fd_ >= 0; }  // false: no flock on this file system

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace dustagg::io
