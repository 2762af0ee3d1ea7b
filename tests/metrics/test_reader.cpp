// Aggregate text reader: both dialects, and an error naming file and line
// for every kind of bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "io/aggregate_text_reader.hpp"

using dustagg::io::AggregateFileError;
using dustagg::io::parse_aggregate_text;
using dustagg::io::read_aggregate_text;

namespace {
const std::string data = std::string(DUSTAGG_SOURCE_DIR) + "/tests/metrics/data/";

// Parses `text` as file "bad.txt" and returns the error message ("" if none).
std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    parse_aggregate_text(in, "bad.txt");
  } catch (const AggregateFileError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(AggregateReader, OwnFormatFindsColumnsByName) {
  const auto a = read_aggregate_text(data + "chain3_dustagg.txt");
  ASSERT_EQ(a.x.size(), 3u);
  EXPECT_TRUE(a.has_header);
  EXPECT_EQ(a.columns.size(), 12u);
  EXPECT_EQ(a.columns[5], "vx");
  EXPECT_DOUBLE_EQ(a.x[0].x, -2.0);
  EXPECT_DOUBLE_EQ(a.r[2], 1.0);
  EXPECT_DOUBLE_EQ(a.values[5][1], 0.5);  // vx of the second sphere
}

TEST(AggregateReader, OwnFormatColumnsMayBeReorderedOrGrow) {
  std::istringstream in("# body r z y x extra\n0 2.5 3 2 1 7\n");
  const auto a = parse_aggregate_text(in, "mem");
  ASSERT_EQ(a.x.size(), 1u);
  EXPECT_DOUBLE_EQ(a.x[0].x, 1.0);
  EXPECT_DOUBLE_EQ(a.x[0].y, 2.0);
  EXPECT_DOUBLE_EQ(a.x[0].z, 3.0);
  EXPECT_DOUBLE_EQ(a.r[0], 2.5);
}

TEST(AggregateReader, ForeignPlainWhitespaceNoHeader) {
  const auto a = read_aggregate_text(data + "dimer_plain.txt");
  ASSERT_EQ(a.x.size(), 2u);
  EXPECT_FALSE(a.has_header);
  EXPECT_DOUBLE_EQ(a.x[0].x, -1.0);
  EXPECT_DOUBLE_EQ(a.x[1].x, 1.0);
}

TEST(AggregateReader, ForeignCommaSeparatedWithNamedHeader) {
  const auto a = read_aggregate_text(data + "dimer_named.csv");  // id, radius, x, y, z
  ASSERT_EQ(a.x.size(), 2u);
  EXPECT_DOUBLE_EQ(a.x[0].z, -1.0);
  EXPECT_DOUBLE_EQ(a.x[1].z, 1.0);
  EXPECT_DOUBLE_EQ(a.r[0], 1.0);
}

TEST(AggregateReader, ForeignTitleLineMeansFirstFourColumns) {
  std::istringstream in("aggregate 17 from code Q\n0,0,0,1,99\n2,0,0,1,99\n");
  const auto a = parse_aggregate_text(in, "mem");
  ASSERT_EQ(a.x.size(), 2u);
  EXPECT_DOUBLE_EQ(a.x[1].x, 2.0);
  EXPECT_DOUBLE_EQ(a.r[1], 1.0);
}

TEST(AggregateReader, ExponentsSignsAndMixedSeparators) {
  std::istringstream in("+1.5e-4,\t-2E-4 , 0  ,1e-4\n");
  const auto a = parse_aggregate_text(in, "mem");
  EXPECT_DOUBLE_EQ(a.x[0].x, 1.5e-4);
  EXPECT_DOUBLE_EQ(a.x[0].y, -2e-4);
  EXPECT_DOUBLE_EQ(a.r[0], 1e-4);
}

TEST(AggregateReader, ErrorsNameFileAndLine) {
  // Each bad input, and the part of the message that must be there.
  EXPECT_EQ(error_of(""), "bad.txt: file is empty: no spheres");
  EXPECT_EQ(error_of("# x y z r\n# only comments\n\n"),
            "bad.txt: no spheres: the file has only comments, blank lines or a header");
  EXPECT_EQ(error_of("0 0 0 1\n0 0 2\n"), "bad.txt:2: missing columns: expected 4 values (as on the first data line), found 3");
  EXPECT_EQ(error_of("# x y z r m\n0 0 0 1 1\n\n2 0 0 1\n"),
            "bad.txt:4: missing columns: expected 5 values (header at line 1), found 4");
  EXPECT_EQ(error_of("0 0 0 1\n2 0 0 1 5\n"), "bad.txt:2: extra columns: expected 4 values (as on the first data line), found 5");
  EXPECT_EQ(error_of("0 0 1\n"), "bad.txt:1: found 3 columns; need at least 4 (x y z r)");
  EXPECT_EQ(error_of("# x y z r\n0 0 0 1\n0 0 abc 1\n"), "bad.txt:3: column 3 ('z'): 'abc' is not a number");
  EXPECT_EQ(error_of("0 0 0 1\n1.2.3 0 0 1\n"), "bad.txt:2: column 1 ('x'): '1.2.3' is not a number");
  EXPECT_EQ(error_of("# x y z r\n0 0 0 -1\n"), "bad.txt:2: column 4 ('r'): radius -1 must be finite and > 0");
  EXPECT_EQ(error_of("0 0 0 0\n"), "bad.txt:1: column 4 ('r'): radius 0 must be finite and > 0");
  EXPECT_EQ(error_of("0 0 0 nan\n"), "bad.txt:1: column 4 ('r'): radius nan must be finite and > 0");
  EXPECT_EQ(error_of("0 inf 0 1\n"), "bad.txt:1: column 2 ('y'): position inf is not finite");
  EXPECT_EQ(error_of("x, y, radius\n0,0,1\n"), "bad.txt:1: header has no column named z (needs x, y, z, r)");
  EXPECT_EQ(error_of("x y x r z\n"), "bad.txt:1: header names column 'x' twice");
}

TEST(AggregateReader, MissingFile) {
  try {
    read_aggregate_text("/nonexistent/agg.txt");
    FAIL() << "no error";
  } catch (const AggregateFileError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/agg.txt: cannot open file");
    EXPECT_EQ(e.line(), 0u);
  }
  try {  // a directory opens as a stream on Linux, and only its reads fail
    read_aggregate_text("/");
    FAIL() << "no error";
  } catch (const AggregateFileError& e) {
    EXPECT_EQ(std::string(e.what()), "/: is a directory, not a file");
  }
}
