#pragma once
// Fragment-library files. A library is a directory:
//   DIR/library.json          metadata: count, size, the full resolved growth configuration
//   DIR/aggregate_NNN.txt     one grown aggregate, every stage:
//       # stage x y z r m vx vy vz wx wy wz body
//     stage M lists the first M spheres as they were right after the aggregate
//     reached M monomers; numpy: a = numpy.loadtxt(f); a[a[:, 0] == M, 1:]
//   DIR/aggregate_NNN.txt.json  its per-collision records and every stage's
//                               structure metrics (stage_metrics[M - 1])
// Aggregate files are written atomically when complete, so an interrupted
// `dustagg library` run keeps every finished aggregate and resumes after them.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "growth/fragment_library.hpp"
#include "growth/grow.hpp"

namespace dustagg::io {

std::string library_aggregate_path(const std::string& dir, std::size_t k);  // k from 0
std::string format_library_aggregate(const LibraryAggregate& a, double density);
void write_library_stages(const std::string& path, const LibraryAggregate& a, double density);  // atomic
// Reads the stages of one file in the library format (AggregateFileError if
// it is not one); read_library also checks that stage M holds M spheres.
LibraryAggregate read_library_aggregate(const std::string& path);
// Reads a library directory; throws ConfigError (key growth.library) naming the
// path if it is missing or holds no aggregate, AggregateFileError for bad files.
FragmentLibrary read_library(const std::string& dir, double density);
// The library a growth plan with M > 1 needs (nothing for monomers): read and
// checked to hold fragments of M (ConfigError naming growth.M otherwise).
// The caller keeps the result alive and points plan.library at it.
std::optional<FragmentLibrary> library_for(const GrowthPlan& plan, const std::string& dir, double density);

}  // namespace dustagg::io
