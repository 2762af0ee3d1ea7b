// `dustagg grow` and `dustagg library`, run as a user would: bit-identical
// output for the same seed, resume from a checkpoint, readable output files
// with metadata, clear configuration errors (exit code 2, key named).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/host_name.hpp"
#include "growth/connectivity.hpp"
#include "growth/grow.hpp"
#include "growth_test_support.hpp"
#include "io/aggregate_file.hpp"
#include "io/aggregate_text_reader.hpp"
#include "io/config.hpp"
#include "io/growth_records.hpp"
#include "io/library_file.hpp"
#include "io/output_lock.hpp"
#include "io/read_growth_config.hpp"
#include "support/run_command.hpp"

namespace dustagg {
namespace {

namespace fs = std::filesystem;
using growth_test::min_distance_ratio;
using growth_test::read_bytes;
using growth_test::read_json;
using growth_test::stores_identical;
using growth_test::TempDir;
using testing::CommandResult;
using testing::run_dustagg;

// The in-process equivalent of `dustagg grow` with these overrides.
io::GrowthConfig config_of(const std::vector<std::string>& sets) {
  Config cfg;
  for (const auto& s : sets) cfg.set(s);
  io::GrowthConfig g = io::read_growth_config(cfg);
  cfg.reject_unknown();
  return g;
}

// Derivation: all randomness is keyed by the seed and the output is printed
// with 17 significant digits, so two runs of the same configuration must
// produce the same bytes, and they must equal the in-process growth of the
// same plan; another seed draws other radii and aims.
TEST(CliGrow, SameSeedGivesBitIdenticalFilesOtherSeedDiffers) {
  TempDir dir("cli_same");
  const std::string a = dir.file("a.txt"), b = dir.file("b.txt"), c = dir.file("c.txt");
  CommandResult r = run_dustagg("grow --N 6 --seed 7 --quiet --out " + a);
  ASSERT_EQ(r.rc, 0) << r.out;
  r = run_dustagg("grow --N 6 --seed 7 --quiet --out " + b);
  ASSERT_EQ(r.rc, 0) << r.out;
  r = run_dustagg("grow --N 6 --seed 8 --quiet --out " + c);
  ASSERT_EQ(r.rc, 0) << r.out;
  const std::string bytes_a = read_bytes(a);
  ASSERT_FALSE(bytes_a.empty());
  EXPECT_EQ(bytes_a, read_bytes(b)) << "same seed, different files";
  EXPECT_NE(bytes_a, read_bytes(c)) << "different seeds, same aggregate";
  // the collision records agree too (the sidecar also holds the wall time, which differs)
  EXPECT_EQ(read_json(a + ".json")["collisions"], read_json(b + ".json")["collisions"]);
  // no checkpoint is left behind after a complete run
  EXPECT_FALSE(fs::exists(a + ".partial"));
  EXPECT_FALSE(fs::exists(a + ".partial.json"));

  // in-process growth of the same plan gives the same bytes
  const io::GrowthConfig g = config_of({"growth.N=6", "growth.seed=7"});
  const GrowthState st = grow(g.plan, g.engine, g.collision);
  EXPECT_EQ(io::format_aggregate(st.aggregate), bytes_a);
}

// One progress line per collision, ending in the estimated time left: with
// the settle criterion also what it would be if every collision to come ran
// to the cap (collision.max_time); with the fixed duration the two are one.
TEST(CliGrow, ProgressLinesEndInTheTimeLeftAndWithTheSettleCriterionAtTheCap) {
  TempDir dir("cli_progress");
  const auto progress_lines = [](const std::string& out) {
    std::vector<std::string> lines;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);)
      if (line.rfind("[grow seed", 0) == 0 && line.find(" N=") != std::string::npos) lines.push_back(line);
    return lines;
  };
  CommandResult r = run_dustagg("grow --N 4 --seed 4 --out " + dir.file("a.txt"));
  ASSERT_EQ(r.rc, 0) << r.out;
  std::vector<std::string> lines = progress_lines(r.out);
  ASSERT_EQ(lines.size(), 3u) << r.out;
  for (const std::string& l : lines) {
    EXPECT_NE(l.find(" eta "), std::string::npos) << l;
    EXPECT_NE(l.find(" at the cap)"), std::string::npos) << l;
  }
  EXPECT_NE(lines.back().find("eta 0 s (0 s at the cap)"), std::string::npos) << lines.back();  // nothing left
  r = run_dustagg("grow --N 3 --seed 4 --set 'collision.duration=\"fixed\"' --set collision.max_time=2e-5 --out " +
                  dir.file("b.txt"));
  ASSERT_EQ(r.rc, 0) << r.out;
  lines = progress_lines(r.out);
  ASSERT_EQ(lines.size(), 2u) << r.out;
  for (const std::string& l : lines) {
    EXPECT_NE(l.find(" eta "), std::string::npos) << l;
    EXPECT_EQ(l.find("at the cap"), std::string::npos) << l;
  }
}

// --progress-every: lines from inside each collision (their text is tested in
// test_collision_progress.cpp), the simulated time rising within a
// collision; showing them leaves the grown aggregate as it is, and 0 or
// --quiet shows none.
TEST(CliGrow, ProgressInsideACollisionLeavesTheGrowthAsItIs) {
  TempDir dir("cli_progress_every");
  const auto inside = [](const std::string& out) {
    const std::string label = "[grow seed 4] ", marker = " in progress: t=";
    std::vector<std::pair<std::string, double>> lines;  // (collision k/C-1, t)
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);) {
      const auto at = line.find(marker);
      if (line.rfind(label, 0) != 0 || at == std::string::npos) continue;
      lines.emplace_back(line.substr(label.size(), at - label.size()), std::stod(line.substr(at + marker.size())));
    }
    return lines;
  };
  CommandResult r = run_dustagg("grow --N 4 --seed 4 --progress-every 0.01 --out " + dir.file("a.txt"));
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto lines = inside(r.out);
  ASSERT_GE(lines.size(), 2u) << r.out;
  EXPECT_EQ(lines.front().first, "1/3") << r.out;
  for (std::size_t k = 1; k < lines.size(); ++k)
    if (lines[k].first == lines[k - 1].first) {
      EXPECT_GT(lines[k].second, lines[k - 1].second) << r.out;
    }
  r = run_dustagg("grow --N 4 --seed 4 --progress-every 0 --out " + dir.file("b.txt"));
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_TRUE(inside(r.out).empty()) << r.out;
  r = run_dustagg("grow --N 4 --seed 4 --progress-every 0.01 --quiet --out " + dir.file("c.txt"));
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(read_bytes(dir.file("a.txt")), read_bytes(dir.file("b.txt")));
  EXPECT_EQ(read_bytes(dir.file("a.txt")), read_bytes(dir.file("c.txt")));
}

// Derivation: the output text has 17 significant digits, which round-trips
// every double, so reading it back gives the state bit for bit; the sidecar
// must hold C - 1 collision records equal to the in-process ones, the
// resolved configuration, the seed and the structure metrics.
TEST(CliGrow, OutputFilesAreReadableAndComplete) {
  TempDir dir("cli_out");
  const std::string out = dir.file("agg.txt");
  const CommandResult r = run_dustagg("grow --N 4 --seed 4 --quiet --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;

  // numpy-style: a header naming the columns, then 12 numbers per line
  std::ifstream in(out);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "# x y z r m vx vy vz wx wy wz body");
  int lines = 0;
  for (std::string line; std::getline(in, line); ++lines) {
    std::istringstream ls(line);
    int cols = 0;
    for (double v; ls >> v;) ++cols;
    EXPECT_EQ(cols, 12) << line;
  }
  EXPECT_EQ(lines, 4);

  const SphereStore s = io::read_aggregate_state(out, 2.25);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(connected_components(s), 1u);
  const io::GrowthConfig g = config_of({"growth.N=4", "growth.seed=4"});
  const GrowthState st = grow(g.plan, g.engine, g.collision);
  EXPECT_TRUE(stores_identical(s, st.aggregate)) << "file state differs from the grown state";
  EXPECT_GT(norm(s.vel[0]), 0.0) << "velocities not stored";
  EXPECT_GT(norm(s.omega[0]), 0.0) << "spins not stored";

  const nlohmann::json j = read_json(out + ".json");
  EXPECT_EQ(j["program"], "dustagg");
  EXPECT_TRUE(j.contains("version"));
  EXPECT_EQ(j["complete"], true);
  EXPECT_EQ(j["seed"], 4);
  EXPECT_EQ(j["N"], 4);
  EXPECT_EQ(j["M"], 1);
  EXPECT_EQ(j["C"], 4);
  EXPECT_EQ(j["mode"], "collisions");
  ASSERT_TRUE(j["collisions"].is_array());
  ASSERT_EQ(j["collisions"].size(), 3u) << "C - 1 records expected";
  for (std::size_t k = 0; k < 3; ++k) {
    const CollisionRecord rec = io::collision_record_from_json(j["collisions"][k]);
    EXPECT_EQ(rec.index, k + 1);
    EXPECT_EQ(rec.speed, st.records[k].speed);
    EXPECT_EQ(rec.steps, st.records[k].steps);
    EXPECT_EQ(rec.simulated_time, st.records[k].simulated_time);
  }
  ASSERT_TRUE(j.contains("metrics"));
  EXPECT_TRUE(j["metrics"].is_object());
  EXPECT_FALSE(j["metrics"].empty());
  // the full resolved configuration, defaults included
  EXPECT_EQ(j["config"]["growth"]["N"], 4);
  EXPECT_EQ(j["config"]["growth"]["seed"], 4);
  EXPECT_EQ(j["config"]["growth"]["T"], 1000.0);
  EXPECT_EQ(j["config"]["monomer"]["distribution"], "lognormal");
  EXPECT_EQ(j["config"]["collision"]["max_time"], 5e-4);
}

TEST(CliGrow, AggregateFileRoundTripsBitForBit) {
  SphereStore s;
  Rng rng({99});
  for (int i = 0; i < 50; ++i) {
    const double r = 1e-5 * std::exp(0.3 * rng.normal());
    s.add({rng.normal() * 1e-5, -rng.uniform() * 3e-5, rng.normal() / 3.0}, r, 2.25,
          {rng.normal(), 1.0 / 3.0, -1e-300 * rng.uniform()}, {rng.normal() * 1e5, 0.0, 7e-310}, i % 3 - 1);
  }
  TempDir dir("roundtrip");
  const std::string path = dir.file("s.txt");
  io::write_aggregate(path, s, {{"note", "test"}});
  const SphereStore t = io::read_aggregate_state(path, 2.25);
  EXPECT_TRUE(stores_identical(s, t));
  EXPECT_EQ(read_json(path + ".json")["note"], "test");
}

// --out and --library are paths, taken as they are: a backslash or a double
// quote in one is part of the name (they used to pass through TOML quoting).
TEST(CliGrow, OutputPathsAreTakenAsTheyAre) {
  TempDir dir("cli_paths");
  const std::string out = dir.file("a\\b \"c\".txt");
  CommandResult r = run_dustagg("grow --N 2 --seed 1 --quiet --out '" + out + "'");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_TRUE(fs::exists(out)) << out;
  EXPECT_EQ(read_json(out + ".json")["config"]["output"]["path"], out);
  r = run_dustagg("grow --N 4 --seed 1 --quiet --set growth.N=1e8 --out '" + out + "'");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("from 1 to 10000000"), std::string::npos) << r.out;
}

// An output path the growth could not write is a configuration error before
// the growth starts, not a failed write after days (a directory: at its
// last write): a directory, a directory's name with a slash, one whose
// directory is a file. A missing directory is made, with its parents, but not
// for a configuration that fails otherwise.
TEST(CliGrow, AnOutputPathThatCannotBeWrittenIsRefusedBeforeTheGrowth) {
  TempDir dir("cli_out_path");
  const std::string file = dir.file("plain.txt");
  std::ofstream(file) << "x\n";
  for (const std::string& bad : {dir.path().string(), dir.file("d") + "/", file + "/x.txt"}) {
    const CommandResult r = run_dustagg("grow --N 2 --seed 1 --quiet --out '" + bad + "'");
    EXPECT_EQ(r.rc, 2) << bad << ":\n" << r.out;
    EXPECT_NE(r.out.find("'output.path': \"" + bad + "\""), std::string::npos) << r.out;
  }
  EXPECT_FALSE(fs::exists(dir.file("d")));
  EXPECT_FALSE(fs::exists(dir.path().string() + ".partial"));
  const std::string nested = dir.file("a/b/agg.txt");
  CommandResult r = run_dustagg("grow --seed 1 --quiet --N 10 --M 2 --library " + dir.file("none") + " --out " + nested);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find(dir.file("none")), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir.file("a"))) << "a failed configuration made the output's directory";
  r = run_dustagg("grow --N 2 --seed 1 --quiet --out " + nested);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_TRUE(fs::exists(nested));
  EXPECT_TRUE(fs::exists(nested + ".json"));
  // a lock file that cannot be made (a directory in its place; the same for one not to be written in)
  const std::string blocked = dir.file("blocked.txt");
  fs::create_directories(blocked + ".lock");
  r = run_dustagg("grow --N 2 --seed 1 --quiet --out " + blocked);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("'output.path': \"" + blocked + "\" (cannot make the lock file " + blocked + ".lock: "),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(blocked + ".partial"));
  // the same for a library's directory
  r = run_dustagg("library " + file + " --size 3 --count 1 --quiet");
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("'dir': \"" + file + "\" (the library's directory, which cannot be made"), std::string::npos)
      << r.out;
}

// A state or library file with a value that cannot be what was written (a
// non-finite velocity, a body id that is not a whole number >= -1, stages that
// do not count up one by one) is refused naming the file, line and column.
TEST(CliGrow, MalformedStateAndLibraryFilesNameTheLineAndColumn) {
  TempDir dir("malformed");
  const std::string head = std::string("# ") + io::aggregate_columns + "\n";
  const std::string ok = "0 0 0 1e-5 9.4e-15 1 2 3 4 5 6 -1\n";
  auto state_error = [&](const std::string& row) -> std::string {
    const std::string path = dir.file("s.txt");
    std::ofstream(path) << head << ok << row;
    try {
      io::read_aggregate_state(path, 2.25);
    } catch (const io::AggregateFileError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(state_error("2e-5 0 0 1e-5 9.4e-15 nan 0 0 0 0 0 -1\n").find("s.txt:3: column 'vx'"), std::string::npos);
  EXPECT_NE(state_error("2e-5 0 0 1e-5 9.4e-15 0 0 0 0 inf 0 -1\n").find(":3: column 'wy'"), std::string::npos);
  EXPECT_NE(state_error("2e-5 0 0 1e-5 9.4e-15 0 0 0 0 0 0 2.5\n").find(":3: column 'body': 2.5"), std::string::npos);
  EXPECT_NE(state_error("2e-5 0 0 1e-5 9.4e-15 0 0 0 0 0 0 -2\n").find("column 'body'"), std::string::npos);
  EXPECT_EQ(state_error("2e-5 0 0 1e-5 9.4e-15 0 0 0 0 0 0 0\n"), "");

  auto library_error = [&](const std::string& rows) -> std::string {
    const std::string path = dir.file("aggregate_001.txt");
    std::ofstream(path) << "# stage x y z r m vx vy vz wx wy wz body\n" << rows;
    try {
      io::read_library_aggregate(path);
    } catch (const io::AggregateFileError& e) {
      return e.what();
    }
    return "";
  };
  const std::string one = "1 0 0 0 1e-5 9.4e-15 0 0 0 0 0 0 -1\n";
  const std::string two = "2 0 0 0 1e-5 9.4e-15 0 0 0 0 0 0 -1\n2 2e-5 0 0 1e-5 9.4e-15 0 0 0 0 0 0 -1\n";
  EXPECT_EQ(library_error(one + two), "");
  EXPECT_NE(library_error(two).find(":2: column 'stage': 2 after stage 0"), std::string::npos);
  EXPECT_NE(library_error("0 0 0 0 1e-5 9.4e-15 0 0 0 0 0 0 -1\n").find("column 'stage'"), std::string::npos);
  EXPECT_NE(library_error(one + "1.5 0 0 0 1e-5 9.4e-15 0 0 0 0 0 0 -1\n").find(":3: column 'stage': 1.5"),
            std::string::npos);
  EXPECT_NE(library_error(one + two + "1 0 0 0 1e-5 9.4e-15 0 0 0 0 0 0 -1\n").find(":5: column 'stage': 1 after stage 2"),
            std::string::npos);
  EXPECT_NE(library_error(one + "2 0 0 0 1e-5 9.4e-15 0 nan 0 0 0 0 -1\n").find(":3: column 'vy'"), std::string::npos);
}

// Writes PATH.partial as the CLI does after stage k (metadata, then state).
void write_checkpoint(const std::string& out, const GrowthState& st, const nlohmann::json& config,
                      double wall_time_s = 0.0, std::optional<double> cpu_time_s = 0.0) {
  nlohmann::ordered_json meta;
  meta["program"] = "dustagg";
  meta["complete"] = false;
  meta["projectiles_used"] = st.projectiles_used;
  meta["wall_time_s"] = wall_time_s;
  if (cpu_time_s) meta["cpu_time_s"] = *cpu_time_s;  // absent: a build that did not record it
  meta["config"] = config;
  auto recs = nlohmann::ordered_json::array();
  for (const auto& r : st.records) recs.push_back(io::to_json(r));
  meta["collisions"] = recs;
  io::write_aggregate(out + ".partial", st.aggregate, meta);
}

// Derivation: a checkpoint holds the exact state after stage k; continuing it
// (every later draw keyed by seed and projectile) must reproduce the
// uninterrupted run's file byte for byte. The checkpoint is the in-process
// stage-k state in the CLI's checkpoint format.
TEST(CliGrow, ResumeFromACheckpointEqualsTheUninterruptedRun) {
  TempDir dir("cli_resume");
  const std::string out = dir.file("r.txt");
  CommandResult r = run_dustagg("grow --N 6 --seed 11 --quiet --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  const std::string reference = read_bytes(out);
  const nlohmann::json config = read_json(out + ".json")["config"];

  // the stage-3 state: the same plan stopped after 3 projectiles
  io::GrowthConfig g = config_of({"growth.N=6", "growth.seed=11"});
  GrowthPlan first3 = g.plan;
  first3.C = first3.N = 3;
  const GrowthState st = grow(first3, g.engine, g.collision);
  ASSERT_EQ(st.projectiles_used, 3u);
  fs::remove(out);
  fs::remove(out + ".json");
  write_checkpoint(out, st, config, 1000.0, 700.0);  // as if the first 3 projectiles had taken 1000 s (700 s of CPU)

  r = run_dustagg("grow --N 6 --seed 11 --resume --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("resuming from"), std::string::npos) << "the checkpoint was not used:\n" << r.out;
  EXPECT_NE(r.out.find("after 3 of 6"), std::string::npos) << r.out;
  EXPECT_EQ(read_bytes(out), reference) << "resumed run differs from the uninterrupted one";
  EXPECT_EQ(read_json(out + ".json")["collisions"].size(), 5u);
  // wall_time_s is the total over the interrupted and the resumed run
  const double wall = read_json(out + ".json")["wall_time_s"].get<double>();
  EXPECT_GT(wall, 1000.0);
  EXPECT_LT(wall, 1000.0 + 600.0);
  // and so is cpu_time_s, which the resumed run's own CPU time adds to
  const double cpu = read_json(out + ".json")["cpu_time_s"].get<double>();
  EXPECT_GT(cpu, 700.0);
  EXPECT_LT(cpu, 700.0 + 600.0);
  EXPECT_FALSE(fs::exists(out + ".partial")) << "checkpoint left behind";

  // a checkpoint without cpu_time_s: the total is not known, so it is null,
  // not the resumed run's share alone
  write_checkpoint(out, st, config, 1000.0, std::nullopt);
  r = run_dustagg("grow --N 6 --seed 11 --resume --quiet --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(read_bytes(out), reference);
  EXPECT_TRUE(read_json(out + ".json")["cpu_time_s"].is_null()) << read_json(out + ".json")["cpu_time_s"];
  EXPECT_GT(read_json(out + ".json")["wall_time_s"].get<double>(), 1000.0);

  // a checkpoint made with another configuration is refused, naming --resume
  write_checkpoint(out, st, config);
  r = run_dustagg("grow --N 6 --seed 12 --resume --quiet --out " + out);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("--resume"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("growth.seed is 12 here, 11 in the checkpoint"), std::string::npos) << r.out;
}

// A wall-time limit of 0 stops after every collision of a run (the first
// collision of a run always runs), checkpoint kept, with exit status 3;
// resuming again and again must give the uninterrupted file byte for byte
// (every draw is keyed by seed and projectile), after exactly C - 2 stops
// (the last collision finishes the growth instead).
void expect_limit_zero_stops_each_collision_and_resumes_to_the_same_file(const std::string& option) {
  TempDir dir("cli" + option);
  const std::string ref = dir.file("ref.txt"), out = dir.file("s.txt");
  CommandResult r = run_dustagg("grow --N 6 --seed 11 --quiet --out " + ref);
  ASSERT_EQ(r.rc, 0) << r.out;

  int stops = 0;
  for (int run = 0; run < 10; ++run) {
    r = run_dustagg("grow --N 6 --seed 11 " + option + " 0 --resume --out " + out);
    if (r.rc == 0) break;
    ASSERT_EQ(r.rc, 3) << r.out;
    ++stops;
    EXPECT_NE(r.out.find("stopped (" + option + " 0 s"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("after " + std::to_string(stops + 1) + " of 6 projectiles"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("is kept: the same command continues it"), std::string::npos) << r.out;  // it has --resume
    ASSERT_TRUE(fs::exists(out + ".partial")) << "no checkpoint kept";
    EXPECT_EQ(read_json(out + ".partial.json")["projectiles_used"].get<int>(), stops + 1);
    EXPECT_FALSE(fs::exists(out)) << "a stopped run wrote the final file";
  }
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(stops, 4);
  EXPECT_EQ(read_bytes(out), read_bytes(ref)) << "stopped and resumed run differs from the uninterrupted one";
  EXPECT_FALSE(fs::exists(out + ".partial")) << "checkpoint left behind";

  // a limit that is never reached changes nothing
  fs::remove(out);
  r = run_dustagg("grow --N 6 --seed 11 --quiet " + option + " 1e6 --out " + out);
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(read_bytes(out), read_bytes(ref));

  r = run_dustagg("grow --N 6 --seed 11 --quiet " + option + " -1 --out " + out);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find(option), std::string::npos) << r.out;
}

TEST(CliGrow, StopAfterKeepsTheCheckpointAndResumesToTheSameFile) {
  expect_limit_zero_stops_each_collision_and_resumes_to_the_same_file("--stop-after");
}

// --stop-before weighs the next collision's steps to the cap at this run's
// pace (seconds_per_particle_step, tested in test_progress_estimate.cpp)
// against the time left; with 0 left every collision after a run's first stops it.
TEST(CliGrow, StopBeforeKeepsTheCheckpointAndResumesToTheSameFile) {
  expect_limit_zero_stops_each_collision_and_resumes_to_the_same_file("--stop-before");
}

// Sequential sticking has no collisions to weigh: --stop-before stops it once
// the limit has passed, as --stop-after does.
TEST(CliGrow, StopBeforeStopsSequentialStickingOnceTheLimitHasPassed) {
  TempDir dir("cli_stop_before_sticking");
  const std::string out = dir.file("s.txt");
  CommandResult r = run_dustagg("grow --N 5 --seed 3 --mode sticking --stop-before 0 --out " + out);
  ASSERT_EQ(r.rc, 3) << r.out;
  EXPECT_NE(r.out.find("stopped (--stop-before 0 s, "), std::string::npos) << r.out;
  EXPECT_EQ(read_json(out + ".partial.json")["projectiles_used"].get<int>(), 2);
  r = run_dustagg("grow --N 5 --seed 3 --mode sticking --quiet --stop-before 1e6 --resume --out " + out);
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_TRUE(fs::exists(out));
}

// A checkpoint is never overwritten by a run that was not asked to continue
// it: without --resume it is an error that names it and says what to do.
TEST(CliGrow, AnUnfinishedRunsCheckpointIsNotOverwrittenWithoutResume) {
  TempDir dir("cli_no_resume");
  const std::string out = dir.file("s.txt");
  CommandResult r = run_dustagg("grow --N 5 --seed 3 --quiet --stop-after 0 --out " + out);
  ASSERT_EQ(r.rc, 3) << r.out;
  EXPECT_NE(r.out.find("is kept: the same command with --resume continues it"), std::string::npos) << r.out;
  const std::string before = read_bytes(out + ".partial") + read_bytes(out + ".partial.json");
  r = run_dustagg("grow --N 5 --seed 3 --quiet --out " + out);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find(out + ".partial"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("continue it with --resume"), std::string::npos) << r.out;
  EXPECT_EQ(read_bytes(out + ".partial") + read_bytes(out + ".partial.json"), before);
  EXPECT_FALSE(fs::exists(out));
  r = run_dustagg("grow --N 5 --seed 3 --quiet --resume --out " + out);
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_FALSE(fs::exists(out + ".partial"));
}

// --resume on a growth that finished (a batch task submitted again) leaves
// it as it is; a finished growth of another configuration there is an error.
TEST(CliGrow, ResumingAFinishedGrowthDoesNothing) {
  TempDir dir("cli_resume_done");
  const std::string out = dir.file("s.txt");
  CommandResult r = run_dustagg("grow --N 4 --seed 3 --quiet --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  const std::string bytes = read_bytes(out) + read_bytes(out + ".json");
  const auto written = fs::last_write_time(out);
  r = run_dustagg("grow --N 4 --seed 3 --resume --out " + out);
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("is finished already (N = 4)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("1/3"), std::string::npos) << "it grew again: " << r.out;
  EXPECT_EQ(read_bytes(out) + read_bytes(out + ".json"), bytes);
  EXPECT_EQ(fs::last_write_time(out), written);
  r = run_dustagg("grow --N 4 --seed 3 --T 300 --quiet --resume --out " + out);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("growth.T is 300.0 here, 1000.0 in it"), std::string::npos) << r.out;
  EXPECT_EQ(read_bytes(out) + read_bytes(out + ".json"), bytes);
  // with the stages kept, they are read back (and a growth to another N is grown)
  const std::string snap = dir.file("snap.txt");
  const std::string args = "grow --N 4 --seed 3 --quiet --set output.snapshots=true --resume --out " + snap;
  ASSERT_EQ(run_dustagg(args).rc, 0);
  const std::string stages = read_bytes(snap + ".stages.txt");
  r = run_dustagg(args);
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(read_bytes(snap + ".stages.txt"), stages);
}

// A run killed after writing its output and before removing its checkpoint
// (of the stage before the last) leaves both. --resume takes the output as
// it is: it grows nothing again (at N = 300 the last collision is an hour),
// and the checkpoint goes. A checkpoint beside an output of another
// configuration is resumed as before, and the output replaced.
TEST(CliGrow, ResumingBesideTheCheckpointAFinishedRunLeftGrowsNothingAgain) {
  TempDir dir("cli_resume_left_checkpoint");
  const std::string out = dir.file("s.txt"), kept = dir.file("kept");
  const std::string args = "grow --N 4 --seed 3 --out " + out;
  // stopped after collisions 1 and 2: the checkpoint of stage 3 of 4
  ASSERT_EQ(run_dustagg(args + " --quiet --stop-after 0").rc, 3);
  ASSERT_EQ(run_dustagg(args + " --quiet --stop-after 0 --resume").rc, 3);
  ASSERT_EQ(read_json(out + ".partial.json")["projectiles_used"].get<int>(), 3);
  fs::create_directories(kept);
  const auto copy_checkpoint = [](const std::string& from, const std::string& to) {
    for (const char* f : {".partial", ".partial.json"}) fs::copy_file(from + f, to + f);
  };
  copy_checkpoint(out, kept + "/s.txt");
  CommandResult r = run_dustagg(args + " --quiet --resume");
  ASSERT_EQ(r.rc, 0) << r.out;
  ASSERT_FALSE(fs::exists(out + ".partial"));
  const std::string bytes = read_bytes(out) + read_bytes(out + ".json");
  const auto written = fs::last_write_time(out);
  for (const char* f : {"", ".json"}) fs::copy_file(out + f, kept + "/done.txt" + f);
  // what the kill leaves
  copy_checkpoint(kept + "/s.txt", out);
  r = run_dustagg(args + " --resume");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("is finished already (N = 4)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("its checkpoint " + out + ".partial"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("3/3 N=4"), std::string::npos) << "it grew the last collision again: " << r.out;
  EXPECT_EQ(read_bytes(out) + read_bytes(out + ".json"), bytes);
  EXPECT_EQ(fs::last_write_time(out), written);
  EXPECT_FALSE(fs::exists(out + ".partial"));
  EXPECT_FALSE(fs::exists(out + ".partial.json"));

  // an output of T = 300 K beside the T = 1000 K checkpoint: that is not the growth it went on to
  const std::string other = dir.file("o.txt");
  ASSERT_EQ(run_dustagg("grow --N 4 --seed 3 --T 300 --quiet --out " + other).rc, 0);
  fs::rename(other, out);
  fs::rename(other + ".json", out + ".json");
  copy_checkpoint(kept + "/s.txt", out);
  r = run_dustagg(args + " --resume");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("3/3 N=4"), std::string::npos) << "the last collision was not grown: " << r.out;
  EXPECT_TRUE(read_bytes(out) + read_bytes(out + ".json") != bytes);  // the times differ
  EXPECT_EQ(read_bytes(out), read_bytes(kept + "/done.txt"));
  EXPECT_EQ(read_json(out + ".json")["collisions"], read_json(kept + "/done.txt.json")["collisions"]);
  EXPECT_FALSE(fs::exists(out + ".partial"));
}

// The estimate decides: with a cap of 1 s (collisions at N = 2-4 settle
// after ~1e-5 s, ~0.1 s of wall time) the next collision at the cap is ~4e10
// steps, hours, so 1000 s stop the run after its first collision, while at
// the default 5e-4 s (seconds) the same 1000 s let it finish. The steps are
// those of the collision's own time step, which follows its speed (dt ~ 1 /
// v for fast impacts): collision 1 here, at 8.9 cm/s, has a time step 17%
// shorter than collision 2, at 5.1 cm/s, so the recent collisions' time
// steps would not give it.
TEST(CliGrow, StopBeforeWeighsTheNextCollisionAtTheCap) {
  TempDir dir("cli_stop_before_cap");
  const std::string out = dir.file("s.txt");
  const std::string args = "grow --N 4 --seed 11 --set collision.max_time=1 --out " + out;
  CommandResult r = run_dustagg(args + " --stop-before 1000");
  ASSERT_EQ(r.rc, 3) << r.out;
  EXPECT_NE(r.out.find("after 2 of 4 projectiles"), std::string::npos) << r.out;
  const std::size_t at = r.out.find("s at the cap (dt = ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const double dt_weighed = std::stod(r.out.substr(at + 19));
  EXPECT_EQ(read_json(out + ".partial.json")["projectiles_used"].get<int>(), 2);
  ASSERT_EQ(run_dustagg(args + " --resume --quiet").rc, 0);
  const auto collisions = read_json(out + ".json")["collisions"];
  const double dt1 = collisions[0]["dt_s"].get<double>(), dt2 = collisions[1]["dt_s"].get<double>();
  EXPECT_NEAR(dt_weighed / dt2, 1.0, 1e-5) << "weighed with another time step than the collision's own";
  EXPECT_GT(dt2 / dt1, 1.1) << "the collisions' time steps no longer differ: the test no longer tells them apart";
  fs::remove(out);
  fs::remove(out + ".json");
  r = run_dustagg("grow --N 4 --seed 11 --quiet --stop-before 1000 --out " + out);
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_TRUE(fs::exists(out));
}

// Derivation: nothing random depends on the target N (every draw is keyed by
// seed and projectile), so a growth to N = 4 continued to N = 7 with --extend
// must be the growth to N = 7 from scratch, byte for byte, whether it goes on
// from the finished file or from a checkpoint; its times are the totals.
TEST(CliGrow, ExtendingASmallerGrowthEqualsTheGrowthFromScratch) {
  TempDir dir("cli_extend");
  const std::string small = dir.file("n4.txt"), ref = dir.file("n7.txt"), out = dir.file("n7_ext.txt");
  CommandResult r = run_dustagg("grow --N 4 --seed 11 --quiet --out " + small);
  ASSERT_EQ(r.rc, 0) << r.out;
  r = run_dustagg("grow --N 7 --seed 11 --quiet --out " + ref);
  ASSERT_EQ(r.rc, 0) << r.out;

  r = run_dustagg("grow --N 7 --seed 11 --extend " + small + " --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("extending from"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("after 4 of 7"), std::string::npos) << r.out;
  EXPECT_EQ(read_bytes(out), read_bytes(ref)) << "extended growth differs from the growth from scratch";
  const nlohmann::json meta = read_json(out + ".json"), small_meta = read_json(small + ".json");
  EXPECT_EQ(meta["collisions"], read_json(ref + ".json")["collisions"]);
  EXPECT_EQ(meta["N"], 7);
  EXPECT_TRUE(meta["complete"].get<bool>());
  EXPECT_GE(meta["wall_time_s"].get<double>(), small_meta["wall_time_s"].get<double>());
  EXPECT_GE(meta["cpu_time_s"].get<double>(), small_meta["cpu_time_s"].get<double>());
  EXPECT_TRUE(fs::exists(small)) << "the grown file extended must be kept";

  // from a checkpoint of the N = 4 run at stage 3, with its recorded times
  io::GrowthConfig g = config_of({"growth.N=7", "growth.seed=11"});
  GrowthPlan first3 = g.plan;
  first3.C = first3.N = 3;
  const GrowthState st = grow(first3, g.engine, g.collision);
  write_checkpoint(small, st, small_meta["config"], 1000.0, 700.0);
  fs::remove(out);
  r = run_dustagg("grow --N 7 --seed 11 --quiet --extend " + small + ".partial --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(read_bytes(out), read_bytes(ref)) << "extended from a checkpoint differs from the growth from scratch";
  EXPECT_GT(read_json(out + ".json")["wall_time_s"].get<double>(), 1000.0);
  EXPECT_GT(read_json(out + ".json")["cpu_time_s"].get<double>(), 700.0);

  // refused, naming --extend: another configuration, a target not larger, no file
  r = run_dustagg("grow --N 7 --seed 12 --quiet --extend " + small + " --out " + out);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("--extend"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("growth.seed is 12 here, 11 in it"), std::string::npos) << r.out;
  r = run_dustagg("grow --N 7 --seed 11 --T 300 --quiet --extend " + small + " --out " + out);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("growth.T"), std::string::npos) << r.out;
  r = run_dustagg("grow --N 4 --seed 11 --quiet --extend " + small + " --out " + out);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("must be larger"), std::string::npos) << r.out;
  r = run_dustagg("grow --N 7 --seed 11 --quiet --extend " + dir.file("none.txt") + " --out " + out);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("no such file"), std::string::npos) << r.out;
}

// The stage of the checkpoint OUT.partial (+ .json) of a monomer run, or 0 if
// there is none or its metadata and state disagree.
std::uint32_t checkpoint_stage(const std::string& out) {
  try {
    if (!fs::exists(out + ".partial.json") || !fs::exists(out + ".partial")) return 0;
    const auto used = read_json(out + ".partial.json").at("projectiles_used").get<std::uint32_t>();
    const std::size_t n = io::read_aggregate_state(out + ".partial", 2.25).size();
    return n == used ? used : 0;
  } catch (const std::exception&) {
    return 0;
  }
}

// A run killed with SIGKILL partway leaves OUT.partial; --resume continues it
// to the same bytes as an uninterrupted run. The kill lands after stage 3 of
// 9: every 2 ms the run is frozen (SIGSTOP) and its checkpoint read, and it
// is killed there, still frozen, once that holds 3 projectiles (so a slow
// test process cannot let the run write on between the look and the kill);
// the six collisions left take far longer (>= 50 ms each), so a run that got
// away is a failure.
TEST(CliGrow, ResumeAfterAKilledRun) {
  TempDir dir("cli_kill");
  const std::string ref = dir.file("ref.txt"), out = dir.file("k.txt");
  CommandResult r = run_dustagg("grow --N 9 --seed 12 --quiet --out " + ref);
  ASSERT_EQ(r.rc, 0) << r.out;

  const pid_t pid = testing::spawn_dustagg({"grow", "--N", "9", "--seed", "12", "--quiet", "--out", out});
  // wait until the checkpoint holds at least 3 projectiles, then kill
  const auto t0 = std::chrono::steady_clock::now();
  std::uint32_t used = 0;
  bool finished = false;
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      finished = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    if (!testing::freeze(pid)) {
      finished = true;  // it ended before the stop
      break;
    }
    // a consistent checkpoint (state and metadata of the same stage): frozen
    // between its two renames it is not (see InconsistentCheckpointIsNotSilentlyResumed)
    used = checkpoint_stage(out);
    if (used >= 3) break;
    kill(pid, SIGCONT);
  }
  if (!finished) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
  ASSERT_FALSE(finished) << "the run finished before its checkpoint held 3 projectiles";
  ASSERT_GE(used, 3u) << "no checkpoint of 3 projectiles within 60 s";
  ASSERT_FALSE(fs::exists(out)) << "a killed run left a final file";
  ASSERT_TRUE(fs::exists(out + ".partial"));
  ASSERT_GT(checkpoint_stage(out), 0u) << "the kill tore the checkpoint";

  r = run_dustagg("grow --N 9 --seed 12 --resume --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("resuming from"), std::string::npos) << r.out;
  EXPECT_EQ(read_bytes(out), read_bytes(ref)) << "resumed after kill differs from the uninterrupted run";
}

// A crash between the two atomic writes of a checkpoint leaves the state and
// the metadata of different stages. Resuming that must be refused (or
// repaired), never silently give an aggregate of the wrong size.
TEST(CliGrow, InconsistentCheckpointIsNotSilentlyResumed) {
  TempDir dir("cli_torn");
  const std::string out = dir.file("t.txt");
  io::GrowthConfig g = config_of({"growth.N=5", "growth.seed=3", "growth.mode=\"sticking\"", "output.path=\"" + out + "\""});
  // the configuration as the CLI resolves it
  CommandResult r = run_dustagg("grow --N 5 --seed 3 --mode sticking --quiet --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  const nlohmann::json config = read_json(out + ".json")["config"];
  fs::remove(out);
  fs::remove(out + ".json");
  GrowthPlan p3 = g.plan;
  p3.N = p3.C = 3;
  GrowthPlan p2 = g.plan;
  p2.N = p2.C = 2;
  GrowthState st3 = grow(p3, g.engine, g.collision);
  const GrowthState st2 = grow(p2, g.engine, g.collision);
  GrowthState torn = st3;
  torn.aggregate = st2.aggregate;  // metadata of stage 3, state of stage 2
  write_checkpoint(out, torn, config);

  // refused, the checkpoint named and left as it was, no result written
  const std::string before = read_bytes(out + ".partial") + read_bytes(out + ".partial.json");
  r = run_dustagg("grow --N 5 --seed 3 --mode sticking --resume --quiet --out " + out);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find(out + ".partial"), std::string::npos) << "error does not name the checkpoint: " << r.out;
  EXPECT_NE(r.out.find("disagree: it was torn by a crash"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out)) << "a refused checkpoint gave a result";
  EXPECT_EQ(read_bytes(out + ".partial") + read_bytes(out + ".partial.json"), before);
}

// Spheres in a state file: its lines that are not the header.
std::size_t sphere_lines(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty() && line[0] != '#';
  return n;
}

// A crash between the two renames of a checkpoint leaves the new state beside
// the old metadata. The checkpoint before it (OUT.partial.prev + .json, hard
// links) is whole: --resume says so and goes on from it, to the same
// aggregate as an uninterrupted run, and does not keep the torn pair as the
// previous one.
TEST(CliGrow, ACheckpointTornByACrashGoesOnFromTheOneBeforeIt) {
  TempDir dir("cli_torn_prev");
  const std::string ref = dir.file("ref.txt"), out = dir.file("t.txt");
  const std::string args = "grow --N 6 --seed 11 ";
  CommandResult r = run_dustagg(args + "--quiet --out " + ref);
  ASSERT_EQ(r.rc, 0) << r.out;
  r = run_dustagg(args + "--quiet --stop-after 0 --out " + out);
  ASSERT_EQ(r.rc, 3) << r.out;
  const std::string partial = out + ".partial", prev = partial + ".prev";
  ASSERT_EQ(read_json(partial + ".json")["projectiles_used"].get<int>(), 2);
  ASSERT_TRUE(fs::exists(prev) && fs::exists(prev + ".json")) << "no previous checkpoint kept";
  EXPECT_EQ(read_json(prev + ".json")["projectiles_used"].get<int>(), 1);
  EXPECT_EQ(sphere_lines(prev), 1u);

  // the tear: the new state (2 spheres) beside the old metadata (1 projectile)
  fs::copy_file(prev + ".json", partial + ".json", fs::copy_options::overwrite_existing);
  ASSERT_EQ(sphere_lines(partial), 2u);
  r = run_dustagg(args + "--stop-after 0 --resume --out " + out);
  ASSERT_EQ(r.rc, 3) << r.out;
  EXPECT_NE(r.out.find("disagree: it was torn by a crash"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("going on from the checkpoint before it, " + prev), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("resuming from " + prev + " after 1 of 6 projectiles"), std::string::npos) << r.out;
  // the previous pair is whole still (the torn one was not kept in its place)
  EXPECT_EQ(read_json(partial + ".json")["projectiles_used"].get<int>(), 2);
  EXPECT_EQ(read_json(prev + ".json")["projectiles_used"].get<std::size_t>(), sphere_lines(prev));

  r = run_dustagg(args + "--quiet --resume --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(read_bytes(out), read_bytes(ref)) << "going on from the previous checkpoint changed the aggregate";
  for (const std::string& f : {partial, partial + ".json", prev, prev + ".json"})
    EXPECT_FALSE(fs::exists(f)) << f << " left behind";
}

// Every bad input exits with code 2 and names the key (or file).
TEST(CliGrow, BadConfigurationIsAClearError) {
  TempDir dir("cli_bad");
  const std::string out = dir.file("never.txt");
  struct Case {
    std::string args, key;
  };
  const std::vector<Case> cases{
      {"--set growth.NN=10", "growth.NN"},
      {"--T=-5", "growth.T"},
      {"--N 10 --M 3 --library " + dir.file("lib"), "growth.M"},
      {"--N 10 --M 2 --C 3 --library " + dir.file("lib"), "growth.N"},
      {"--mode bogus", "growth.mode"},
      {"--set monomer.distribution=bogus", "monomer.distribution"},
      {"--set growth.weld=maybe", "growth.weld"},
      {"--N 10 --M 2", "growth.library"},
      {"--set collision.duration=forever", "collision.duration"},
  };
  for (const auto& c : cases) {
    const CommandResult r = run_dustagg("grow --quiet --out " + out + " " + c.args);
    EXPECT_EQ(r.rc, 2) << c.args << ":\n" << r.out;
    EXPECT_NE(r.out.find(c.key), std::string::npos) << c.args << ": message does not name " << c.key << ":\n" << r.out;
  }
  EXPECT_FALSE(fs::exists(out)) << "a failed configuration wrote output";

  // a missing library directory is named
  const std::string missing = dir.file("no_such_library");
  CommandResult r = run_dustagg("grow --quiet --N 10 --M 2 --out " + out + " --library " + missing);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find(missing), std::string::npos) << r.out;

  // an unknown key in a config file names the key and the file
  const std::string cfg = dir.file("bad.toml");
  std::ofstream(cfg) << "[growth]\nN = 4\nNN = 5\n";
  r = run_dustagg("grow " + cfg + " --quiet --out " + out);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("growth.NN"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bad.toml"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("--set"), std::string::npos) << "--out is not where the key came from:\n" << r.out;
  // a config file that does not exist is named
  r = run_dustagg("grow " + dir.file("absent.toml") + " --quiet --out " + out);
  EXPECT_NE(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("absent.toml"), std::string::npos) << r.out;

  // M larger than the library's size (a library of 3-monomer aggregates)
  const std::string lib = dir.file("small_lib");
  fs::create_directories(lib);
  GrowthPlan plan = make_plan(3, 1, std::nullopt);
  plan.mode = GrowthMode::sticking;
  LibraryAggregate agg;
  GrowthCallbacks cb;
  cb.on_stage = [&](const GrowthState& st) { agg.stages.push_back(stage_projectile(st.aggregate)); };
  grow(plan, EngineConfig{}, CollisionSettings{}, cb);
  io::write_library_stages(io::library_aggregate_path(lib, 0), agg, 2.25);
  r = run_dustagg("grow --quiet --N 8 --M 4 --out " + out + " --library " + lib);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("growth.M"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("size 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(lib), std::string::npos) << r.out;
  // an empty directory is not a library
  const std::string empty = dir.file("empty_lib");
  fs::create_directories(empty);
  r = run_dustagg("grow --quiet --N 8 --M 2 --out " + out + " --library " + empty);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find(empty), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

// `dustagg library` writes every stage of K monomer-grown aggregates, and
// `dustagg grow --M` draws fragments from it; the CLI result equals the
// in-process growth from the library it reads.
TEST(CliGrow, LibraryThenFragmentGrowth) {
  TempDir dir("cli_lib");
  const std::string lib = dir.file("lib");
  CommandResult r = run_dustagg("library " + lib + " --count 2 --size 3 --seed 5 --quiet");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_TRUE(fs::exists(lib + "/library.json"));
  const nlohmann::json meta = read_json(lib + "/library.json");
  EXPECT_EQ(meta["count"], 2);
  EXPECT_EQ(meta["size"], 3);
  const FragmentLibrary L = io::read_library(lib, 2.25);
  ASSERT_EQ(L.aggregates.size(), 2u);
  EXPECT_EQ(L.max_stage(), 3u);
  for (const auto& a : L.aggregates) {
    ASSERT_EQ(a.stages.size(), 3u);
    for (std::size_t m = 0; m < 3; ++m) {
      ASSERT_EQ(a.stages[m].size(), m + 1);
      // stage m + 1 extends stage m: the first m radii are the same monomers
      if (m > 0) {
        for (std::size_t i = 0; i < m; ++i) EXPECT_EQ(a.stages[m].radius[i], a.stages[m - 1].radius[i]);
      }
      SphereStore s;
      for (std::size_t i = 0; i <= m; ++i) s.add(a.stages[m].pos[i], a.stages[m].radius[i], 2.25);
      EXPECT_EQ(connected_components(s), 1u) << "stage " << m + 1 << " not connected";
    }
  }
  EXPECT_NE(L.aggregates[0].stages[2].radius, L.aggregates[1].stages[2].radius) << "both aggregates identical";
  // every stage's structure metrics are in the aggregate's sidecar, those of
  // the stage's own spheres as the stage file holds them: stage 1 is one
  // sphere (a_eff = its radius, P_abc = 0 in the solid convention), and the
  // last stage's equal the final state's
  for (std::size_t k = 0; k < 2; ++k) {
    const nlohmann::json j = read_json(io::library_aggregate_path(lib, k) + ".json");
    ASSERT_EQ(j["stage_metrics"].size(), 3u);
    for (std::size_t m = 0; m < 3; ++m) {
      EXPECT_EQ(j["stage_metrics"][m]["N"], m + 1);
      const Projectile& stage = L.aggregates[k].stages[m];
      SphereStore s;
      for (std::size_t i = 0; i <= m; ++i) s.add(stage.pos[i], stage.radius[i], 2.25);
      const nlohmann::json expected = io::metrics_json(s, 2.25);
      for (const char* key : {"R_g", "P_abc", "P_KBM", "A"}) {
        if (expected.at(key).is_null()) {  // undefined for this stage (NaN)
          EXPECT_TRUE(j["stage_metrics"][m].at(key).is_null()) << "stage " << m + 1 << ", " << key;
          continue;
        }
        const double e = expected.at(key).get<double>();
        EXPECT_NEAR(j["stage_metrics"][m].at(key).get<double>(), e, 1e-12 * std::abs(e) + 1e-15)
            << "stage " << m + 1 << ", " << key;
      }
    }
    EXPECT_NEAR(j["stage_metrics"][0]["a_eff"].get<double>(), L.aggregates[k].stages[0].radius[0], 1e-12 * 1e-5);
    EXPECT_NEAR(j["stage_metrics"][0]["P_abc"].get<double>(), 0.0, 1e-9);
    EXPECT_EQ(j["stage_metrics"][2], j["metrics"]);
  }
  // rerunning keeps the finished aggregates (a regrown one would be the
  // same bytes, so the modification time tells kept from regrown)
  const std::string before = read_bytes(io::library_aggregate_path(lib, 0));
  const auto written = fs::last_write_time(io::library_aggregate_path(lib, 0));
  r = run_dustagg("library " + lib + " --count 2 --size 3 --seed 5");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(read_bytes(io::library_aggregate_path(lib, 0)), before);
  EXPECT_EQ(fs::last_write_time(io::library_aggregate_path(lib, 0)), written) << "a finished aggregate was regrown";
  EXPECT_NE(r.out.find("exists, kept"), std::string::npos) << r.out;

  const std::string out = dir.file("frag.txt");
  r = run_dustagg("grow --N 6 --M 3 --seed 2 --quiet --library " + lib + " --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  const SphereStore s = io::read_aggregate_state(out, 2.25);
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(connected_components(s), 1u);
  EXPECT_GT(min_distance_ratio(s), 0.9);
  EXPECT_EQ(read_json(out + ".json")["collisions"].size(), 1u);

  io::GrowthConfig g = config_of({"growth.N=6", "growth.M=3", "growth.seed=2", "growth.library=\"" + lib + "\""});
  g.plan.library = &L;
  const GrowthState st = grow(g.plan, g.engine, g.collision);
  EXPECT_TRUE(stores_identical(st.aggregate, s));
}

// Rerunning `dustagg library` on a directory made with another configuration
// (here: another size, seed and temperature) must not keep the old aggregates
// under new metadata: either refuse, or regrow them.
// A library run stopped after every collision (--stop-after 0) goes on from
// the aggregate in progress, its stages checkpointed with it: run again and
// again it must give the uninterrupted library byte for byte (stage files
// and every collision record), after one stop per collision that does not
// finish an aggregate: 2 aggregates of 4 monomers, 3 collisions each.
TEST(CliGrow, LibraryStoppedPartwayResumesTheAggregateInProgress) {
  TempDir dir("cli_lib_stop");
  const std::string ref = dir.file("ref"), lib = dir.file("lib");
  CommandResult r = run_dustagg("library " + ref + " --count 2 --size 4 --seed 5 --quiet");
  ASSERT_EQ(r.rc, 0) << r.out;

  int stops = 0;
  for (int run = 0; run < 12; ++run) {
    r = run_dustagg("library " + lib + " --count 2 --size 4 --seed 5 --stop-after 0");
    if (r.rc == 0) break;
    ASSERT_EQ(r.rc, 3) << r.out;
    ++stops;
    if (stops > 1) {
      EXPECT_NE(r.out.find("resuming from"), std::string::npos) << r.out;
    }
    // library has no --resume: the same command goes on
    EXPECT_NE(r.out.find("is kept: the same command continues it"), std::string::npos) << r.out;
    const std::string partial = (stops <= 2 ? io::library_aggregate_path(lib, 0) : io::library_aggregate_path(lib, 1)) +
                                ".final.partial";
    ASSERT_TRUE(fs::exists(partial + ".stages")) << r.out;
    const LibraryAggregate st = io::read_library_aggregate(partial + ".stages");
    EXPECT_EQ(st.stages.size(), static_cast<std::size_t>(stops <= 2 ? stops + 1 : stops - 1));
  }
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(stops, 4);  // after collisions 1 and 2 of each aggregate; collision 3 finishes it
  for (std::size_t k = 0; k < 2; ++k) {
    const std::string a = io::library_aggregate_path(ref, k), b = io::library_aggregate_path(lib, k);
    EXPECT_EQ(read_bytes(b), read_bytes(a)) << "aggregate " << k + 1 << " differs from the uninterrupted library";
    EXPECT_EQ(read_json(b + ".json")["collisions"], read_json(a + ".json")["collisions"]);
    EXPECT_EQ(read_json(b + ".json")["stage_metrics"], read_json(a + ".json")["stage_metrics"]);
    EXPECT_FALSE(fs::exists(b + ".final.partial.stages")) << "stage checkpoint left behind";
  }
}

// --only K grows aggregate K alone with its own seed: aggregates grown one by
// one (as array tasks would) make the library of one run, byte for byte.
TEST(CliGrow, LibraryAggregatesGrownOneByOneMakeTheSameLibrary) {
  TempDir dir("cli_lib_only");
  const std::string ref = dir.file("ref"), lib = dir.file("lib");
  CommandResult r = run_dustagg("library " + ref + " --count 2 --size 3 --seed 5 --quiet");
  ASSERT_EQ(r.rc, 0) << r.out;
  r = run_dustagg("library " + lib + " --count 2 --size 3 --seed 5 --quiet --only 2");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_FALSE(fs::exists(io::library_aggregate_path(lib, 0))) << "--only 2 grew aggregate 1 too";
  EXPECT_EQ(read_bytes(io::library_aggregate_path(lib, 1)), read_bytes(io::library_aggregate_path(ref, 1)));
  r = run_dustagg("library " + lib + " --count 2 --size 3 --seed 5 --quiet --only 1");
  ASSERT_EQ(r.rc, 0) << r.out;
  for (std::size_t k = 0; k < 2; ++k)
    EXPECT_EQ(read_bytes(io::library_aggregate_path(lib, k)), read_bytes(io::library_aggregate_path(ref, k)));
  EXPECT_EQ(read_bytes(lib + "/library.json"), read_bytes(ref + "/library.json"));

  r = run_dustagg("library " + lib + " --count 2 --size 3 --seed 5 --quiet --only 3");
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("--only"), std::string::npos) << r.out;
}

// `grow` that keeps every stage (output.snapshots) resumes too, and a
// checkpoint without its stages is refused, naming --resume.
TEST(CliGrow, GrowthKeepingEveryStageResumesWithItsStages) {
  TempDir dir("cli_snap_resume");
  const std::string ref = dir.file("ref.txt"), out = dir.file("s.txt");
  const std::string args = "grow --N 5 --seed 4 --set output.snapshots=true --quiet ";
  CommandResult r = run_dustagg(args + "--out " + ref);
  ASSERT_EQ(r.rc, 0) << r.out;
  r = run_dustagg(args + "--stop-after 0 --out " + out);
  ASSERT_EQ(r.rc, 3) << r.out;
  ASSERT_TRUE(fs::exists(out + ".partial.stages"));
  const std::string stages = read_bytes(out + ".partial.stages");
  r = run_dustagg(args + "--resume --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(read_bytes(out), read_bytes(ref));
  EXPECT_EQ(read_bytes(out + ".stages.txt"), read_bytes(ref + ".stages.txt")) << "resumed stages differ";
  EXPECT_FALSE(fs::exists(out + ".partial.stages"));

  // the same checkpoint without its stages
  fs::remove(out);
  r = run_dustagg(args + "--stop-after 0 --out " + out);
  ASSERT_EQ(r.rc, 3) << r.out;
  fs::remove(out + ".partial.stages");
  r = run_dustagg(args + "--resume --out " + out);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("--resume"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("stages"), std::string::npos) << r.out;
  // with fewer stages than projectiles
  {
    std::ofstream f(out + ".partial.stages");
    f << stages.substr(0, stages.find("\n2 ")) << "\n";  // stage 1 only
  }
  r = run_dustagg(args + "--resume --out " + out);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("disagree: it was torn"), std::string::npos) << r.out;
  // and with as many stages, of another growth: the last stage is not the state
  const std::string other = dir.file("other.txt");
  r = run_dustagg("grow --N 5 --seed 5 --set output.snapshots=true --quiet --stop-after 0 --out " + other);
  ASSERT_EQ(r.rc, 3) << r.out;
  fs::copy_file(other + ".partial.stages", out + ".partial.stages", fs::copy_options::overwrite_existing);
  r = run_dustagg(args + "--resume --out " + out);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("is not its state: it was torn"), std::string::npos) << r.out;
}

// A library whose array tasks are not all done (--only) is not drawn from:
// the growth would depend on which aggregates happened to be there.
TEST(CliGrow, AnUnfinishedLibraryIsAnErrorNamingTheMissingAggregate) {
  TempDir dir("cli_lib_partial");
  const std::string lib = dir.file("lib"), out = dir.file("f.txt");
  CommandResult r = run_dustagg("library " + lib + " --count 2 --size 2 --seed 1 --only 1 --quiet");
  ASSERT_EQ(r.rc, 0) << r.out;
  r = run_dustagg("grow --N 4 --M 2 --seed 1 --quiet --library " + lib + " --out " + out);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("holds 1 of the 2 aggregates"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(io::library_aggregate_path(lib, 1)), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
  r = run_dustagg("library " + lib + " --count 2 --size 2 --seed 1 --only 2 --quiet");
  ASSERT_EQ(r.rc, 0) << r.out;
  r = run_dustagg("grow --N 4 --M 2 --seed 1 --quiet --library " + lib + " --out " + out);
  EXPECT_EQ(r.rc, 0) << r.out;
}

// A library leaves its aggregates and nothing of the growths behind them,
// output.snapshots (the growth's own stage file) included.
TEST(CliGrow, LibraryLeavesOnlyItsFiles) {
  TempDir dir("cli_lib_files");
  const std::string lib = dir.file("lib");
  const CommandResult r = run_dustagg("library " + lib + " --count 2 --size 3 --seed 2 --quiet --set output.snapshots=true");
  ASSERT_EQ(r.rc, 0) << r.out;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(lib)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  const std::vector<std::string> expected{"aggregate_001.txt", "aggregate_001.txt.json", "aggregate_002.txt",
                                          "aggregate_002.txt.json", "library.json"};
  EXPECT_EQ(names, expected);
}

// A library run that dies after an aggregate's growth, while it measures
// the stages or writes them (seconds at N = 300), leaves that growth's
// output beside its checkpoint; the next run takes the growth as it is,
// without growing its last collision again, and makes the same aggregate.
// (The death here: the aggregate's sidecar cannot be written.)
TEST(CliGrow, ALibraryRunThatDiesAfterAGrowthLeavesItForTheNextRun) {
  TempDir dir("cli_lib_after_growth");
  const std::string ref = dir.file("ref"), lib = dir.file("lib");
  const std::string args = " --count 1 --size 4 --seed 5";
  ASSERT_EQ(run_dustagg("library " + ref + args + " --quiet").rc, 0);
  const std::string path = io::library_aggregate_path(lib, 0);
  fs::create_directories(path + ".json/in_the_way");  // a directory where the sidecar goes
  CommandResult r = run_dustagg("library " + lib + args + " --quiet");
  ASSERT_EQ(r.rc, 1) << r.out;
  ASSERT_TRUE(fs::exists(path + ".final")) << r.out;
  ASSERT_EQ(read_json(path + ".final.partial.json")["projectiles_used"].get<int>(), 3);
  ASSERT_FALSE(fs::exists(path));
  fs::remove_all(path + ".json");
  r = run_dustagg("library " + lib + args);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("is finished already (N = 4)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("3/3 N=4"), std::string::npos) << "it grew the last collision again: " << r.out;
  const std::string a = io::library_aggregate_path(ref, 0);
  EXPECT_EQ(read_bytes(path), read_bytes(a));
  EXPECT_EQ(read_json(path + ".json")["collisions"], read_json(a + ".json")["collisions"]);
  EXPECT_EQ(read_json(path + ".json")["stage_metrics"], read_json(a + ".json")["stage_metrics"]);
  for (const auto& e : fs::directory_iterator(lib))
    EXPECT_EQ(e.path().string().find(".final"), std::string::npos) << e.path() << " left behind";
}

// A library run on a directory where another process grows an aggregate
// (here this test holds that aggregate's lock) is refused with status 2,
// naming the directory, the aggregate and the holder, and leaves it alone.
TEST(CliGrow, ALibraryAggregateThatAnotherProcessGrowsIsLeftToIt) {
  TempDir dir("cli_lib_in_use");
  const std::string lib = dir.file("lib");
  const std::string growth = io::library_aggregate_path(lib, 0) + ".final";
  fs::create_directories(lib);
  const std::string holder = "host " + host_name() + ", pid " + std::to_string(getpid());
  CommandResult r;
  {
    const io::OutputLock other(growth);
    r = run_dustagg("library " + lib + " --count 1 --size 3 --seed 2 --quiet");
    EXPECT_EQ(read_bytes(growth + ".lock"), holder + "\n");
  }
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("'dir': \"" + lib + "\" (another process is growing its aggregate 1 (" + growth +
                       ".lock is held by " + holder + "): one library run on a directory at a time, or one aggregate each with --only K)"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(growth + ".partial"));
  r = run_dustagg("library " + lib + " --count 1 --size 3 --seed 2 --quiet");
  EXPECT_EQ(r.rc, 0) << r.out;
}

TEST(CliGrow, LibraryRerunWithAnotherConfigurationIsNotSilentlyMixed) {
  TempDir dir("cli_lib_mix");
  const std::string lib = dir.file("lib");
  CommandResult r = run_dustagg("library " + lib + " --count 1 --size 2 --seed 1 --quiet");
  ASSERT_EQ(r.rc, 0) << r.out;
  const std::string meta = read_bytes(lib + "/library.json");
  const std::string agg = read_bytes(io::library_aggregate_path(lib, 0));
  // another size, or the same size with another configuration: refused, the library untouched
  const std::vector<std::pair<std::string, std::string>> others{{"--size 3", "size 2, here 3"},
                                                                {"--size 2 --T 300", "growth.T is 1000.0 there, 300.0 here"}};
  for (const auto& [other, why] : others) {
    r = run_dustagg("library " + lib + " --count 1 " + other + " --seed 1 --quiet");
    EXPECT_EQ(r.rc, 2) << other << ": " << r.out;
    EXPECT_NE(r.out.find("another size or configuration"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(why), std::string::npos) << r.out;
    EXPECT_EQ(read_bytes(lib + "/library.json"), meta) << other;
    EXPECT_EQ(read_bytes(io::library_aggregate_path(lib, 0)), agg) << other;
  }
  EXPECT_EQ(io::read_library(lib, 2.25).max_stage(), 2u);
}

}  // namespace
}  // namespace dustagg
