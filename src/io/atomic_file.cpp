#include "io/atomic_file.hpp"

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include "core/host_name.hpp"

namespace dustagg::io {
namespace {

// The start of the temporary file names of path written on host:
// "NAME.tmp.HOST." (the PID follows), NAME being path's file name.
std::string temporary_prefix(const std::string& path, const std::string& host) {
  return std::filesystem::path(path).filename().string() + ".tmp." + host + ".";
}

std::string temporary_path(const std::string& path, const std::string& host) {
  return path + ".tmp." + host + "." + std::to_string(::getpid());
}

// Removes from dir the temporary files (NAME.tmp.HOST.PID, NAME.tmp.HOST.
// one of prefixes) that a process of this host left when it was killed in the
// middle of a write: those whose PID no longer exists here and that were last
// written over an hour ago (a write takes seconds at most, so this also spares
// a writer whose PID this process cannot see: another PID namespace under the
// same host name). A living PID's file (another writer of the same path, or a
// PID taken again) and other hosts' files (array tasks on a shared directory)
// are left alone. One scan of dir for all its files of a write. Best effort: a
// failure here changes nothing.
void remove_stale_temporaries(const std::string& dir, const std::vector<std::string>& prefixes) {
  namespace fs = std::filesystem;
  constexpr auto min_age = std::chrono::hours(1);
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const auto prefix = std::find_if(prefixes.begin(), prefixes.end(), [&](const std::string& q) {
      return name.size() > q.size() && name.compare(0, q.size(), q) == 0;
    });
    if (prefix == prefixes.end()) continue;
    const std::string digits = name.substr(prefix->size());
    if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    const long pid = std::stol(digits);
    if (pid <= 0 || pid == ::getpid()) continue;
    std::error_code time_ec;
    const auto written = fs::last_write_time(it->path(), time_ec);
    if (time_ec || fs::file_time_type::clock::now() - written < min_age) continue;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) ::unlink(it->path().c_str());
  }
}

// Writes content to tmp and flushes it to disk; on any failure removes tmp
// and throws, naming it.
void write_and_flush(const std::string& tmp, std::string_view content) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
  auto fail = [&](const char* what) {
    const std::string err = std::strerror(errno);
    ::close(fd);
    ::unlink(tmp.c_str());
    throw std::runtime_error(std::string("cannot ") + what + " " + tmp + ": " + err);
  };
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t w = ::write(fd, content.data() + done, content.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      fail("write");
    }
    done += static_cast<std::size_t>(w);
  }
  if (::fsync(fd) != 0) fail("flush");
  if (::close(fd) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot write " + tmp + ": " + err);
  }
}

std::string directory_of(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return dir.empty() ? "." : dir;
}

// Flushes a directory, so that a rename into it survives a power loss (best
// effort: some file systems do not allow it).
void flush_directory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void write_files_atomically(const std::vector<std::pair<std::string, std::string_view>>& files) {
  const std::string host = host_name();
  std::vector<std::string> tmps;
  try {
    for (const auto& [path, content] : files) {
      tmps.push_back(temporary_path(path, host));
      write_and_flush(tmps.back(), content);
    }
  } catch (...) {
    for (const auto& t : tmps) ::unlink(t.c_str());
    throw;
  }
  for (std::size_t k = 0; k < files.size(); ++k)
    if (std::rename(tmps[k].c_str(), files[k].first.c_str()) != 0) {
      const std::string err = std::strerror(errno);
      for (std::size_t l = k; l < tmps.size(); ++l) ::unlink(tmps[l].c_str());
      throw std::runtime_error("cannot rename " + tmps[k] + " to " + files[k].first + ": " + err);
    }
  // each directory once, with the temporary-name prefixes of its files
  std::vector<std::pair<std::string, std::vector<std::string>>> dirs;
  for (const auto& f : files) {
    const std::string d = directory_of(f.first);
    auto it = std::find_if(dirs.begin(), dirs.end(), [&](const auto& e) { return e.first == d; });
    if (it == dirs.end()) it = dirs.insert(dirs.end(), {d, {}});
    it->second.push_back(temporary_prefix(f.first, host));
  }
  for (const auto& [d, prefixes] : dirs) {
    flush_directory(d);
    remove_stale_temporaries(d, prefixes);
  }
}

void rename_over(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0)
    throw std::runtime_error("cannot rename " + from + " to " + to + ": " + std::strerror(errno));
  flush_directory(directory_of(to));
}

void write_file_atomically(const std::string& path, std::string_view content) {
  write_files_atomically({{path, content}});
}

}  // namespace dustagg::io
