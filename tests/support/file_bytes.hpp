#pragma once
// A file's whole content, byte for byte ("" if it cannot be read): what the
// tests compare outputs by.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace dustagg::testing {

inline std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace dustagg::testing
