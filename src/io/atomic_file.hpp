#pragma once
// Atomic file writes: the content goes to PATH.tmp.HOST.PID, is flushed to
// disk, then renamed over PATH (and the directory flushed), so a crash leaves
// either the old file or the new one, never half of one, and processes
// writing the same file at once (array tasks on a shared library directory)
// do not write into each other's temporary file: the last rename wins.
// A process killed in the middle of a write leaves its temporary file; the
// next write of PATH on the same host removes it (once that PID is gone and
// the file is over an hour old).
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace dustagg::io {

void write_file_atomically(const std::string& path, std::string_view content);

// Several files that belong together (a state and its metadata): every one is
// written and flushed to its temporary file first, then they are renamed in
// the order given, back to back, so that a crash leaves them apart only in the
// microseconds between two renames, not for the time a flush takes.
void write_files_atomically(const std::vector<std::pair<std::string, std::string_view>>& files);

// Renames FROM over TO (one step: TO is the old file or the new one, never
// neither) and flushes TO's directory; throws, naming both, on failure.
void rename_over(const std::string& from, const std::string& to);

}  // namespace dustagg::io
