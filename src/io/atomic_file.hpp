#pragma once
// Atomic file writes: the content goes to PATH.tmp, is flushed to disk, then
// renamed over PATH, so a crash leaves either the old file or the new one,
// never half of one.
#include <string>
#include <string_view>

namespace dustagg::io {

void write_file_atomically(const std::string& path, std::string_view content);

}  // namespace dustagg::io
