#pragma once
// Reader for aggregates stored as plain text, one sphere per line.
//
// Two dialects, told apart by their first lines:
//  1. dustagg's own files: a header comment naming the columns,
//       # x y z r m vx vy vz wx wy wz body
//     then whitespace-separated numbers. Columns are found by name, so new
//     columns may be added later. Other '#' lines are comments.
//  2. foreign files (aggregates from other codes): `x y z r` per line,
//     separated by whitespace and/or commas, an optional header line
//     (the first non-comment line, when it is not all numbers) and '#'
//     comments. A header that names x, y, z and r (or "radius"; case is
//     ignored) is used by name; a header naming none of them is taken as a
//     title and the first four columns are x y z r.
// A '#' line is the header only when it is the first non-blank line and holds
// nothing but column names (letters, digits, '_'), x, y, z and r among them;
// any other '#' line is a comment, even one that mentions x y z r in prose.
//
// Every problem (missing file, empty file, missing or extra columns, a value
// that is not a number, a non-finite position, a radius that is not finite
// and > 0) throws AggregateFileError, whose message names the file and line:
//   "agg.txt:7: column 4 ('r'): radius -1 must be finite and > 0".
#include <cstddef>
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace dustagg::io {

class AggregateFileError : public std::runtime_error {
 public:
  // line 0: about the whole file.
  AggregateFileError(std::string file, std::size_t line, const std::string& message);
  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }

 private:
  std::string file_;
  std::size_t line_;
};

struct AggregateText {
  std::vector<Vec3> x;                       // sphere centres (file units, [cm] for dustagg files)
  std::vector<double> r;                     // radii, > 0
  std::vector<std::string> columns;          // column names (x y z r when the file has no header)
  std::vector<std::vector<double>> values;   // values[c][i]: column c of sphere i
  std::vector<std::size_t> line;             // line[i]: the file's line of sphere i (from 1)
  bool has_header = false;
};

// Reads a file; `path` is used in error messages.
AggregateText read_aggregate_text(const std::string& path);

// Column `name` of sphere i, which must be there and finite (the reader
// checks only the positions and radii); otherwise an AggregateFileError
// naming the file's line and the column. `path` as in the messages above.
double finite_value(const AggregateText& t, const std::string& path, const char* name, std::size_t i);

// Parses a stream; `name` stands for the file in error messages.
AggregateText parse_aggregate_text(std::istream& in, const std::string& name);

}  // namespace dustagg::io
