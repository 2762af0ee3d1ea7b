#pragma once
// This machine's host name, as files written here name it (the temporary
// files of io/atomic_file.hpp, the holder of io/output_lock.hpp); "host"
// where it cannot be had.
#include <cstdio>
#include <string>

#include <unistd.h>

namespace dustagg {

inline std::string host_name() {
  char host[256] = "host";
  if (::gethostname(host, sizeof host) != 0) std::snprintf(host, sizeof host, "host");
  host[sizeof host - 1] = '\0';
  return host;
}

}  // namespace dustagg
