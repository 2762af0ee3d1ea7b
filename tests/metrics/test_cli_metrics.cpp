// `dustagg metrics` end to end: the built binary on small files, every
// --format, warnings on stderr naming the file, and a bad file's error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "metrics/aggregate_metrics.hpp"
#include "support/file_bytes.hpp"
#include "test_shapes.hpp"

namespace {
const std::string data = std::string(DUSTAGG_SOURCE_DIR) + "/tests/metrics/data/";

struct Result {
  int rc;
  std::string out, err;
};

Result run(const std::string& args) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto tag = std::to_string(std::hash<std::string>{}(args));
  const auto out = dir / ("dustagg_metrics_" + tag + ".out"), err = dir / ("dustagg_metrics_" + tag + ".err");
  const std::string cmd = std::string("'") + DUSTAGG_BINARY + "' metrics " + args + " >'" + out.string() + "' 2>'" +
                          err.string() + "'";
  const int status = std::system(cmd.c_str());
  Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, dustagg::testing::read_bytes(out), dustagg::testing::read_bytes(err)};
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep)) v.push_back(item);
  return v;
}
}  // namespace

// Expected values: SPEC section 8 (dimer P_abc = 1 - 2/sqrt6, chain of 3
// P_KBM = 262/343), solid convention.
TEST(CliMetrics, CsvHasHeaderAndOneRowPerFile) {
  const auto r = run("'" + data + "dimer_plain.txt' '" + data + "chain3_dustagg.txt' --format csv");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto lines = split(r.out, '\n');
  ASSERT_EQ(lines.size(), 3u);
  const auto head = split(lines[0], ',');
  EXPECT_EQ(head[0], "file");
  EXPECT_EQ(head[1], "N");
  std::size_t p_abc = 0, p_kbm = 0;
  for (std::size_t c = 0; c < head.size(); ++c) {
    if (head[c] == "P_abc") p_abc = c;
    if (head[c] == "P_KBM") p_kbm = c;
  }
  ASSERT_GT(p_abc, 0u);
  const auto dimer = split(lines[1], ','), chain = split(lines[2], ',');
  ASSERT_EQ(dimer.size(), head.size());
  EXPECT_EQ(dimer[1], "2");
  EXPECT_NEAR(std::stod(dimer[p_abc]), 1.0 - 2.0 / std::sqrt(6.0), 1e-14);  // full precision in CSV
  EXPECT_NEAR(std::stod(chain[p_kbm]), 262.0 / 343.0, 1e-14);
  // Both files are too small for D_f: the warning names the file.
  EXPECT_NE(r.err.find("dustagg: warning: " + data + "dimer_plain.txt: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("box-counting"), std::string::npos);
}

TEST(CliMetrics, JsonIsAnArrayOfObjects) {
  const auto r = run("'" + data + "dimer_named.csv' --format json --convention point-mass");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["N"], 2);
  // Point-mass dimer: P_abc undefined -> null, with the reason in "warnings".
  EXPECT_TRUE(j[0]["P_abc"].is_null());
  EXPECT_TRUE(j[0]["draine_satisfied"].is_null());
  EXPECT_FALSE(j[0]["warnings"].empty());
  // Point-mass dimer: I_perp = 2 m, alpha = 2/(0.8 * 2^(2/3)) each, alpha3 = 0:
  // R_KBM^2 = a_eff^2 (2 alpha)/3 = 5/3, P_KBM = 1 - 2 (3/5)^(3/2).
  EXPECT_NEAR(j[0]["P_KBM"].get<double>(), 1.0 - 2.0 * std::pow(0.6, 1.5), 1e-12);
  EXPECT_NE(r.err.find("dimer_named.csv: equivalent ellipsoid has a zero axis"), std::string::npos) << r.err;
}

TEST(CliMetrics, TableIsAligned) {
  const auto r = run("'" + data + "dimer_plain.txt' '" + data + "dimer_micron.txt'");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto lines = split(r.out, '\n');
  ASSERT_EQ(lines.size(), 3u);
  // Aligned: every line has the same length, and P_abc (6 significant
  // digits) is the same for the unit and the micron dimer (shape only).
  EXPECT_EQ(lines[0].size(), lines[1].size());
  EXPECT_EQ(lines[1].size(), lines[2].size());
  EXPECT_NE(lines[0].find("P_abc"), std::string::npos);
  EXPECT_NE(lines[1].find("0.183503"), std::string::npos);
  EXPECT_NE(lines[2].find("0.183503"), std::string::npos);
}

TEST(CliMetrics, DensityChangesMassOnly) {
  const auto a = run("'" + data + "dimer_plain.txt' --format json --density 1");
  ASSERT_EQ(a.rc, 0) << a.err;
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_NEAR(j[0]["mass"].get<double>(), 8.0 / 3.0 * M_PI, 1e-12);  // 2 x 4/3 pi r^3 x 1 g/cm^3
  EXPECT_NEAR(j[0]["P_abc"].get<double>(), 1.0 - 2.0 / std::sqrt(6.0), 1e-14);
}

TEST(CliMetrics, BadInputFailsWithFileAndLine) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto bad = dir / "dustagg_metrics_bad_radius.txt";
  std::ofstream(bad) << "# x y z r\n0 0 0 1\n2 0 0 -1\n";
  const auto r = run("'" + data + "dimer_plain.txt' '" + bad.string() + "'");
  std::filesystem::remove(bad);
  EXPECT_NE(r.rc, 0);
  EXPECT_TRUE(r.out.empty()) << r.out;  // no partial table
  EXPECT_NE(r.err.find(bad.string() + ":3: column 4 ('r'): radius -1 must be finite and > 0"), std::string::npos)
      << r.err;
  const auto missing = run("/nonexistent/agg.txt");
  EXPECT_NE(missing.rc, 0);
  EXPECT_NE(missing.err.find("/nonexistent/agg.txt: cannot open file"), std::string::npos) << missing.err;
  const auto density = run("'" + data + "dimer_plain.txt' --density -2");
  EXPECT_NE(density.rc, 0);
  EXPECT_NE(density.err.find("--density"), std::string::npos) << density.err;
  const auto format = run("'" + data + "dimer_plain.txt' --format xml");
  EXPECT_EQ(format.rc, 2);
  EXPECT_NE(format.err.find("--format"), std::string::npos) << format.err;
  // a file of every stage of a growth is not one aggregate
  const auto stages = dir / "dustagg_metrics_stages.txt";
  std::ofstream(stages) << "# stage x y z r\n1 0 0 0 1\n2 0 0 0 1\n2 2 0 0 1\n";
  const std::string quoted = std::string("'") + stages.string() + "'";
  const auto st = run(quoted);
  std::filesystem::remove(stages);
  EXPECT_EQ(st.rc, 2);
  EXPECT_TRUE(st.out.empty()) << st.out;
  EXPECT_NE(st.err.find(stages.string()), std::string::npos) << st.err;
  EXPECT_NE(st.err.find("every stage"), std::string::npos) << st.err;
}

// A 300-sphere BPCA aggregate in micron-sized monomers, [cm], written with 17
// significant digits from test_shapes::ballistic_aggregate(300, 2024, 1e-4):
// every dimensionless metric must equal that of the same aggregate built
// with unit radii (shape metrics do not depend on the length unit).
TEST(CliMetrics, RealisticFileMatchesLibraryAndIsUnitFree) {
  const auto r = run("'" + data + "bpca300_um.txt' --format json");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // 300 spheres: every value defined
  const auto j = nlohmann::json::parse(r.out)[0];
  const auto s = dustagg::test_shapes::ballistic_aggregate(300, 2024);
  const auto m = dustagg::metrics::compute_metrics(s.x, s.r);
  EXPECT_EQ(j["N"], 300);
  EXPECT_NEAR(j["P_abc"].get<double>(), m.P_abc, 1e-9);
  EXPECT_NEAR(j["P_KBM"].get<double>(), m.P_KBM, 1e-9);
  EXPECT_NEAR(j["P_gcs"].get<double>(), m.P_gcs, 1e-9);
  EXPECT_NEAR(j["A"].get<double>(), m.asymmetry, 1e-9);
  EXPECT_NEAR(j["S"].get<double>(), m.stretch, 1e-9);
  EXPECT_NEAR(j["D_f_box"].get<double>(), m.D_f_box, 1e-6);
  EXPECT_NEAR(j["D_f_mass_radius"].get<double>(), m.D_f_mass_radius, 1e-6);
  EXPECT_NEAR(j["coordination"].get<double>(), m.coordination, 1e-12);
  EXPECT_NEAR(j["a_eff"].get<double>(), 1e-4 * m.a_eff, 1e-13);
}

// A row written twice (the sphere on top of itself) is named in a warning:
// each sphere is counted whole, so the porosities are off. A grown
// aggregate (its contacts overlap by a small fraction of a radius) has none.
TEST(CliMetrics, ASphereOnTopOfAnotherIsWarnedOf) {
  const auto dir = std::filesystem::temp_directory_path() / "dustagg_metrics_twice";
  std::filesystem::create_directories(dir);
  const auto twice = dir / "chain3_twice.txt";
  {
    std::ofstream out(twice);
    out << "# x y z r\n-2 0 0 1\n0 0 0 1\n2 0 0 1\n0 0 0 1\n";
  }
  const auto r = run(std::string("'") + twice.string() + "' --format json");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("chain3_twice.txt: 1 pair(s) of spheres overlap so far that the centre of one lies inside "
                       "the other (the first: spheres 2 and 4,"),
            std::string::npos)
      << r.err;
  const auto j = nlohmann::json::parse(r.out)[0];
  int overlap_warnings = 0;  // beside those of a set too small for a fractal dimension
  for (const auto& w : j["warnings"]) overlap_warnings += w.get<std::string>().find("overlap so far") != std::string::npos;
  EXPECT_EQ(overlap_warnings, 1) << j["warnings"];
  // the two coincident spheres: 2 + 3 contacts (each touches both ends, and its twin)
  EXPECT_DOUBLE_EQ(j["coordination"].get<double>(), 2.0 * 5.0 / 4.0);
  std::filesystem::remove_all(dir);

  const auto grown = run(std::string("'") + DUSTAGG_SOURCE_DIR +
                         "/results/validation/N10_near0.01_vs_fixed/A_seed001.txt' --format json");
  ASSERT_EQ(grown.rc, 0) << grown.err;
  EXPECT_EQ(grown.err.find("overlap so far"), std::string::npos) << grown.err;
}

// '-' reads the aggregate from standard input (another program's output
// piped in): the same row as the file, named '-'; a bad line is reported as
// stdin's; '-' twice is refused.
TEST(CliMetrics, ADashReadsStandardInput) {
  const std::string file = data + "dimer_plain.txt";
  const auto from_file = run(std::string("'") + file + "' --format csv");
  const auto piped = run(std::string("- --format csv <'") + file + "'");
  ASSERT_EQ(from_file.rc, 0) << from_file.err;
  ASSERT_EQ(piped.rc, 0) << piped.err;
  const auto a = split(from_file.out, '\n'), b = split(piped.out, '\n');
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0], a[0]);
  EXPECT_EQ(b[1], std::string("-") + a[1].substr(a[1].find(',')));
  const auto bad_file = std::filesystem::temp_directory_path() / "dustagg_metrics_bad_stdin.txt";
  std::ofstream(bad_file) << "0 0 0 1\n2 0 0 -1\n";
  const auto bad = run(std::string("- <'") + bad_file.string() + "'");
  std::filesystem::remove(bad_file);
  EXPECT_EQ(bad.rc, 1);
  EXPECT_NE(bad.err.find("stdin:2: column 4 ('r'): radius -1 must be finite and > 0"), std::string::npos) << bad.err;
  const auto twice = run("- - <'" + file + "'");
  EXPECT_EQ(twice.rc, 2);
  EXPECT_NE(twice.err.find("standard input can be read once"), std::string::npos) << twice.err;
}
