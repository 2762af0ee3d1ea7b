#pragma once
// Atomic file writes: the content goes to PATH.tmp.HOST.PID, is flushed to
// disk, then renamed over PATH, so a crash leaves either the old file or the
// new one, never half of one, and processes writing the same file at once
// (array tasks on a shared library directory) do not write into each other's
// temporary file: the last rename wins.
#include <string>
#include <string_view>

namespace dustagg::io {

void write_file_atomically(const std::string& path, std::string_view content);

}  // namespace dustagg::io
