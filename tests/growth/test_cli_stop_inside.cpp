// `dustagg grow` and `dustagg library` stopped inside a collision (--stop-at,
// SIGTERM, SIGHUP, a broken stderr pipe), or killed after a timed save
// (--collision-save-every), keep the collision in progress beside the
// checkpoint (OUT.partial.collision + .json, cli/growth_run.hpp), and
// --resume goes on from the step where it stopped: the final files are byte
// for byte those of the run that never stopped.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "growth_test_support.hpp"
#include "io/collision_snapshot_file.hpp"
#include "io/library_file.hpp"
#include "support/run_command.hpp"

namespace dustagg {
namespace {

namespace fs = std::filesystem;
using growth_test::read_bytes;
using growth_test::read_json;
using growth_test::TempDir;
using testing::CommandResult;
using testing::run_dustagg;

// --stop-at 0 stops each run at the second settle check it makes (a run's
// first check never stops it, so each run goes on by at least one check):
// here five runs stop inside collision 1, then one without a limit finishes.
TEST(CliStopInside, StopAtStopsInsideACollisionAndResumesToTheSameFile) {
  TempDir dir("cli_stop_at");
  const std::string ref = dir.file("ref.txt"), out = dir.file("s.txt");
  CommandResult r = run_dustagg("grow --N 6 --seed 11 --quiet --out " + ref);
  ASSERT_EQ(r.rc, 0) << r.out;

  const std::string collision = out + ".partial.collision";
  std::uint64_t last_steps = 0;
  for (int run = 0; run < 5; ++run) {
    r = run_dustagg("grow --N 6 --seed 11 --stop-at 0 --out " + out + (run ? " --resume" : ""));
    ASSERT_EQ(r.rc, 3) << r.out;
    EXPECT_NE(r.out.find("stopped (--stop-at 0 s, "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("in collision 1 of 5, at step "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("the collision in progress " + collision + " are kept"), std::string::npos) << r.out;
    if (run) {
      EXPECT_NE(r.out.find("going on with collision 1 from step " + std::to_string(last_steps)), std::string::npos)
          << r.out;
    }
    ASSERT_TRUE(fs::exists(collision)) << r.out;
    const nlohmann::json meta = read_json(collision + ".json");
    EXPECT_EQ(meta.at("collision").get<int>(), 1);
    EXPECT_EQ(meta.at("projectiles_used").get<int>(), 1);
    const auto steps = meta.at("steps").get<std::uint64_t>();
    EXPECT_GT(steps, last_steps) << "a stopped run did not go on";
    last_steps = steps;
    EXPECT_FALSE(fs::exists(out));
  }
  r = run_dustagg("grow --N 6 --seed 11 --resume --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  {
    // collision 1, gone on with, counts in this run's pace with the steps this run did of it: an estimate at
    // once (at the cap: not 0, which is what no pace gives)
    const std::size_t at = r.out.find("[grow seed 11] 1/5 N=2 ");
    ASSERT_NE(at, std::string::npos) << r.out;
    const std::string line = r.out.substr(at, r.out.find('\n', at) - at);
    EXPECT_TRUE(std::regex_search(line, std::regex(R"(eta [0-9.]+ (s|min|h|d) \([1-9][0-9.]* (s|min|h|d) at the cap\))")))
        << line;
  }

  EXPECT_EQ(read_bytes(out), read_bytes(ref)) << "stopped inside a collision and resumed differs from the unbroken run";
  EXPECT_EQ(read_json(out + ".json")["collisions"], read_json(ref + ".json")["collisions"]);
  EXPECT_FALSE(fs::exists(collision)) << "collision in progress left behind";
  EXPECT_FALSE(fs::exists(collision + ".json"));
  EXPECT_FALSE(fs::exists(out + ".partial"));
}

// An extension stopped in its first collision goes on from there too (its
// own checkpoint starts as the grown file's state).
TEST(CliStopInside, AnExtensionStoppedInItsFirstCollisionGoesOnFromThere) {
  TempDir dir("cli_stop_at_extend");
  const std::string ref = dir.file("ref.txt"), small = dir.file("small.txt"), out = dir.file("s.txt");
  CommandResult r = run_dustagg("grow --N 6 --seed 11 --quiet --out " + ref);
  ASSERT_EQ(r.rc, 0) << r.out;
  r = run_dustagg("grow --N 4 --seed 11 --quiet --out " + small);
  ASSERT_EQ(r.rc, 0) << r.out;
  r = run_dustagg("grow --N 6 --seed 11 --quiet --stop-at 0 --extend " + small + " --out " + out);
  ASSERT_EQ(r.rc, 3) << r.out;
  EXPECT_NE(r.out.find("in collision 4 of 5"), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(out + ".partial"));
  ASSERT_TRUE(fs::exists(out + ".partial.collision"));
  r = run_dustagg("grow --N 6 --seed 11 --resume --extend " + small + " --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("going on with collision 4 from step "), std::string::npos) << r.out;
  EXPECT_EQ(read_bytes(out), read_bytes(ref));
  EXPECT_EQ(read_json(out + ".json")["collisions"], read_json(ref + ".json")["collisions"]);
}

// A collision file that is not the state its json names (torn, or edited) is
// left alone, said so, and the collision runs again from its start: the same file.
TEST(CliStopInside, AForeignCollisionFileIsLeftAloneAndTheCollisionRunsAgain) {
  TempDir dir("cli_stop_at_torn");
  const std::string ref = dir.file("ref.txt"), out = dir.file("s.txt");
  CommandResult r = run_dustagg("grow --N 5 --seed 4 --quiet --out " + ref);
  ASSERT_EQ(r.rc, 0) << r.out;
  r = run_dustagg("grow --N 5 --seed 4 --quiet --stop-at 0 --out " + out);
  ASSERT_EQ(r.rc, 3) << r.out;
  const std::string collision = out + ".partial.collision";
  {
    std::fstream f(collision, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('\x5a');
  }
  r = run_dustagg("grow --N 5 --seed 4 --resume --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find(collision + " is left alone ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("collision 1 runs again from its start"), std::string::npos) << r.out;
  EXPECT_EQ(read_bytes(out), read_bytes(ref));
  EXPECT_FALSE(fs::exists(collision));

  // and one of another configuration (here: its checkpoint) is not taken either
  r = run_dustagg("grow --N 5 --seed 4 --quiet --stop-at 0 --out " + out + ".b");
  ASSERT_EQ(r.rc, 3) << r.out;
  r = run_dustagg("grow --N 5 --seed 5 --quiet --stop-at 0 --out " + out + ".c");
  ASSERT_EQ(r.rc, 3) << r.out;
  fs::copy_file(out + ".c.partial.collision", out + ".b.partial.collision", fs::copy_options::overwrite_existing);
  fs::copy_file(out + ".c.partial.collision.json", out + ".b.partial.collision.json",
                fs::copy_options::overwrite_existing);
  r = run_dustagg("grow --N 5 --seed 4 --resume --out " + out + ".b");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("is left alone (it was made with another configuration (growth.seed"), std::string::npos)
      << r.out;
  EXPECT_EQ(read_bytes(out + ".b"), read_bytes(ref));
}

// Grows the unbroken run of the growth these tests stop (N = 9, seed 12)
// into DIR/ref.txt; returns that path.
std::string grow_reference(const TempDir& dir) {
  const std::string ref = dir.file("ref.txt");
  const CommandResult r = run_dustagg("grow --N 9 --seed 12 --quiet --out " + ref);
  EXPECT_EQ(r.rc, 0) << r.out;
  return ref;
}

// Waits until the spawned run's checkpoint holds 3 projectiles (a little into
// the next collision), calling poll() between looks; false if the run ended
// before (status then has its wait status).
template <class Poll>
bool wait_for_three_projectiles(pid_t pid, const std::string& out, int& status, Poll poll) {
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    try {
      if (fs::exists(out + ".partial.json") && read_json(out + ".partial.json").at("projectiles_used").get<int>() >= 3)
        return true;
    } catch (const std::exception&) {
    }
    poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

// Starts the growth into out (stderr to log), sends it sig a little after
// its checkpoint holds 3 projectiles, and waits for it: its wait status in
// status.
void run_and_signal(const std::string& out, const std::string& log, int sig, int& status) {
  const pid_t pid = testing::spawn_dustagg({"grow", "--N", "9", "--seed", "12", "--out", out}, log);
  ASSERT_TRUE(wait_for_three_projectiles(pid, out, status, [] {}))
      << "the run finished before its checkpoint held 3 projectiles";
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, sig);
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
}

// The run was stopped with exit status 3, keeping the checkpoint (and the
// collision in progress); --resume gives the unbroken run's file ref.
void expect_stopped_and_resumed_to(int status, const std::string& out, const std::string& ref, const char* why) {
  ASSERT_TRUE(WIFEXITED(status)) << why << " ended the process (signal " << WTERMSIG(status)
                                 << ") instead of stopping the growth";
  EXPECT_EQ(WEXITSTATUS(status), 3);
  ASSERT_FALSE(fs::exists(out));
  ASSERT_TRUE(fs::exists(out + ".partial"));
  const CommandResult r = run_dustagg("grow --N 9 --seed 12 --resume --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(read_bytes(out), read_bytes(ref)) << "stopped by " << why << " and resumed differs from the unbroken run";
}

// Two runs of one output: while one grows it (its lock held), another (with
// --resume, as a batch task submitted twice) is refused with status 2 before
// it reads or writes anything, naming the one that grows it; once that one
// has stopped, the same command goes on from its checkpoint.
TEST(CliStopInside, ASecondRunOfTheSameOutputIsRefusedWhileTheFirstGrowsIt) {
  TempDir dir("cli_two_runs");
  const std::string ref = grow_reference(dir), out = dir.file("k.txt");
  const pid_t pid = testing::spawn_dustagg({"grow", "--N", "9", "--seed", "12", "--out", out}, dir.file("log.txt"));
  int status = 0;
  ASSERT_TRUE(wait_for_three_projectiles(pid, out, status, [] {}))
      << "the run finished before its checkpoint held 3 projectiles";
  ASSERT_TRUE(testing::freeze(pid)) << "the run finished before the second one";
  const std::string kept = read_bytes(out + ".partial") + read_bytes(out + ".partial.json");
  CommandResult r = run_dustagg("grow --N 9 --seed 12 --resume --out " + out);
  const std::string after = read_bytes(out + ".partial") + read_bytes(out + ".partial.json");
  kill(pid, SIGCONT);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("'output.path': \"" + out + "\" (another process is growing it (" + out +
                       ".lock is held by host "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(", pid " + std::to_string(pid) + "): wait for it to end"), std::string::npos) << r.out;
  EXPECT_EQ(after, kept) << "the refused run changed the checkpoint";
  kill(pid, SIGTERM);
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_FALSE(fs::exists(out + ".lock")) << "a stopped run left its lock file";
  r = run_dustagg("grow --N 9 --seed 12 --quiet --resume --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(read_bytes(out), read_bytes(ref));
  EXPECT_FALSE(fs::exists(out + ".lock"));
}

// SIGTERM (a batch system's time limit, `kill`) and SIGHUP (the terminal or
// ssh session of the run gone) stop the run at its next settle check with
// exit status 3, keeping the checkpoint and the collision in progress;
// --resume gives the unbroken run's file.
void expect_signal_stops_and_resume_gives_the_same_file(int sig, const std::string& name) {
  TempDir dir("cli_" + name);
  const std::string ref = grow_reference(dir), out = dir.file("k.txt");

  const std::string log = dir.file("log.txt");
  int status = 0;
  ASSERT_NO_FATAL_FAILURE(run_and_signal(out, log, sig, status));
  EXPECT_NE(read_bytes(log).find("stopped (" + name + ") "), std::string::npos) << read_bytes(log);
  expect_stopped_and_resumed_to(status, out, ref, name.c_str());
}

TEST(CliStopInside, SigtermStopsTheRunAndResumeGivesTheSameFile) {
  expect_signal_stops_and_resume_gives_the_same_file(SIGTERM, "SIGTERM");
}

TEST(CliStopInside, SighupStopsTheRunAndResumeGivesTheSameFile) {
  expect_signal_stops_and_resume_gives_the_same_file(SIGHUP, "SIGHUP");
}

// Under nohup (SIGHUP ignored from the start) a SIGHUP changes nothing: the
// run goes on to the unbroken run's file.
TEST(CliStopInside, SighupUnderNohupIsIgnored) {
  TempDir dir("cli_nohup");
  const std::string ref = grow_reference(dir), out = dir.file("k.txt");
  const pid_t pid = testing::spawn_program(
      {"nohup", DUSTAGG_BINARY, "grow", "--N", "9", "--seed", "12", "--out", out}, dir.file("log.txt"));
  int status = 0;
  ASSERT_TRUE(wait_for_three_projectiles(pid, out, status, [] {}))
      << "the run finished before its checkpoint held 3 projectiles (exit " << WEXITSTATUS(status) << ")";
  kill(pid, SIGHUP);
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "SIGHUP ended the process under nohup (signal " << WTERMSIG(status) << ")";
  EXPECT_EQ(WEXITSTATUS(status), 0) << read_bytes(dir.file("log.txt"));
  EXPECT_EQ(read_bytes(out), read_bytes(ref));
}

// The reader of the run's stderr goes (`dustagg grow ... 2>&1 | tee log` and
// tee ends, or the script that started it is killed): the run's next write
// there (a progress line) raises SIGPIPE, which stops the run as SIGTERM does
// instead of ending the process with the collision in progress lost; the
// stop message, unwritable, does not end it before its exit status 3.
TEST(CliStopInside, ABrokenStderrPipeStopsTheRunAndResumeGivesTheSameFile) {
  TempDir dir("cli_sigpipe");
  const std::string ref = grow_reference(dir), out = dir.file("k.txt");
  int fds[2];
  ASSERT_EQ(pipe2(fds, O_CLOEXEC), 0);  // the run gets the write end as its stderr, and neither end else
  const pid_t pid = testing::spawn_program(
      {DUSTAGG_BINARY, "grow", "--N", "9", "--seed", "12", "--progress-every", "0.001", "--out", out}, "", fds[1]);
  close(fds[1]);
  fcntl(fds[0], F_SETFL, O_NONBLOCK);
  std::string err;
  const auto drain = [&] {
    char buf[4096];
    for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) err.append(buf, static_cast<std::size_t>(n));
  };
  int status = 0;
  ASSERT_TRUE(wait_for_three_projectiles(pid, out, status, drain))
      << "the run finished before its checkpoint held 3 projectiles:\n" << err;
  drain();
  EXPECT_NE(err.find("in progress"), std::string::npos) << "no progress line read:\n" << err;
  close(fds[0]);  // the reader goes
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  expect_stopped_and_resumed_to(status, out, ref, "a broken stderr pipe");
}

// A timed save that fails (a full disk, a file server gone for a while; here
// a directory with a file in it stands where the new state goes, so that
// every save fails, and its removal at each stage too) only warns: the run
// goes on to the unbroken run's file and exit status 0, instead of ending
// with the collision in progress lost for the sake of its insurance.
TEST(CliStopInside, AFailedTimedSaveWarnsAndTheRunGoesOn) {
  TempDir dir("cli_failed_save");
  const std::string ref = grow_reference(dir), out = dir.file("k.txt");
  const std::string blocker = io::next_collision_state(out + ".partial.collision");
  fs::create_directories(fs::path(blocker) / "x");
  CommandResult r = run_dustagg("grow --N 9 --seed 12 --quiet --collision-save-every 0.01 --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out.substr(0, 2000);
  EXPECT_NE(r.out.find("dustagg: warning: [grow seed 12] could not save collision "), std::string::npos)
      << r.out.substr(0, 2000);
  EXPECT_EQ(read_bytes(out), read_bytes(ref));
  EXPECT_FALSE(fs::exists(out + ".partial"));
}

// A stop whose save of the collision in progress fails is an error (exit
// status 1) that says the checkpoint is kept, and --resume goes on from it
// to the unbroken run's file once the save's way is clear.
TEST(CliStopInside, AStopThatCannotSaveItsCollisionSaysWhatIsKept) {
  TempDir dir("cli_stop_unsaved");
  const std::string ref = grow_reference(dir), out = dir.file("k.txt");
  const std::string blocker = io::next_collision_state(out + ".partial.collision");
  fs::create_directories(fs::path(blocker) / "x");
  const std::string log = dir.file("log.txt");
  int status = 0;
  ASSERT_NO_FATAL_FAILURE(run_and_signal(out, log, SIGTERM, status));
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string err = read_bytes(log);
  EXPECT_NE(err.find("dustagg: error: stopped (SIGTERM) in collision "), std::string::npos) << err;
  EXPECT_NE(err.find(", which could not be saved (cannot rename "), std::string::npos) << err;
  EXPECT_NE(err.find("the checkpoint " + out + ".partial is kept: the same command with --resume goes on from it"),
            std::string::npos)
      << err;
  ASSERT_TRUE(fs::exists(out + ".partial"));
  fs::remove_all(blocker);
  const CommandResult r = run_dustagg("grow --N 9 --seed 12 --resume --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(read_bytes(out), read_bytes(ref));
}

// --collision-save-every writes the collision in progress while the run goes
// on, so that one killed outright (SIGKILL: no chance to save) goes on from
// the last save: the process is frozen (SIGSTOP) again and again, at any point
// of its saves, until the collision files on disk read as a pair of collision
// >= 3 (they must read as one at every freeze: a save replaces a pair in
// steps that each leave one whole), killed there, and --resume goes on from
// that pair's step to the unbroken run's file.
TEST(CliStopInside, AKilledRunGoesOnFromTheLastTimedSave) {
  TempDir dir("cli_sigkill");
  const std::string ref = grow_reference(dir), out = dir.file("k.txt");

  const std::string collision = out + ".partial.collision";
  const pid_t pid = testing::spawn_dustagg(
      {"grow", "--N", "9", "--seed", "12", "--collision-save-every", "0.001", "--out", out}, dir.file("log.txt"));
  const auto t0 = std::chrono::steady_clock::now();
  std::uint64_t saved_steps = 0;
  int saved_collision = 0;
  int status = 0;
  while (saved_steps == 0) {
    ASSERT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(60)) << "no collision file seen";
    ASSERT_NE(waitpid(pid, &status, WNOHANG), pid) << "the run finished before a save of collision 3 was seen";
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
    ASSERT_TRUE(testing::freeze(pid)) << "the run finished before a save of collision 3 was seen";
    std::string why;  // a pair on disk as --resume reads it (a save in progress leaves the one before)
    if (const auto f = io::read_collision_snapshot(collision, why); f && f->snapshot.index >= 3) {
      saved_steps = f->snapshot.steps;
      saved_collision = static_cast<int>(f->snapshot.index);
    }
    if (!why.empty()) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      FAIL() << "a save left no whole pair: " << why;
    }
    if (saved_steps == 0) kill(pid, SIGCONT);
  }
  kill(pid, SIGKILL);
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_FALSE(fs::exists(out));

  const CommandResult r = run_dustagg("grow --N 9 --seed 12 --resume --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("going on with collision " + std::to_string(saved_collision) + " from step " +
                       std::to_string(saved_steps) + " "),
            std::string::npos)
      << r.out;
  EXPECT_EQ(read_bytes(out), read_bytes(ref)) << "killed and resumed from a timed save differs from the unbroken run";
  EXPECT_EQ(read_json(out + ".json")["collisions"], read_json(ref + ".json")["collisions"]);
  EXPECT_FALSE(fs::exists(collision)) << "collision in progress left behind";
}

// The library's aggregates stop and go on the same way.
TEST(CliStopInside, LibraryStoppedInsideCollisionsMakesTheSameLibrary) {
  TempDir dir("cli_lib_stop_at");
  const std::string ref = dir.file("ref"), lib = dir.file("lib");
  CommandResult r = run_dustagg("library " + ref + " --count 1 --size 4 --seed 5 --quiet");
  ASSERT_EQ(r.rc, 0) << r.out;
  int stops = 0;
  for (int run = 0; run < 400; ++run) {
    r = run_dustagg("library " + lib + " --count 1 --size 4 --seed 5 --quiet --stop-at 0.02");
    if (r.rc == 0) break;
    ASSERT_EQ(r.rc, 3) << r.out;
    ++stops;
  }
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_GE(stops, 3);
  const std::string a = io::library_aggregate_path(ref, 0), b = io::library_aggregate_path(lib, 0);
  EXPECT_EQ(read_bytes(b), read_bytes(a)) << "the library aggregate differs from the unbroken one";
  EXPECT_EQ(read_json(b + ".json")["collisions"], read_json(a + ".json")["collisions"]);
  EXPECT_FALSE(fs::exists(b + ".final.partial.collision"));
}

// A stop signal that was blocked when the run started (a launcher's thread
// with it blocked: the mask is inherited) and already pending stops the run
// as soon as it can take it, inside collision 1; before, it stayed pending
// and the run went on to the end (exit 0).
TEST(CliStopInside, AStopSignalPendingAtTheStartStopsTheRun) {
  TempDir dir("cli_pending");
  const std::string ref = grow_reference(dir), out = dir.file("k.txt");
  CommandResult r =
      testing::run_dustagg_with_pending(SIGTERM, {"grow", "--N", "9", "--seed", "12", "--quiet", "--out", out});
  ASSERT_EQ(r.rc, 3) << r.out;
  EXPECT_NE(r.out.find("stopped (SIGTERM) in collision 1 of 8, at step "), std::string::npos) << r.out;
  r = run_dustagg("grow --N 9 --seed 12 --quiet --resume --out " + out);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(read_bytes(out), read_bytes(ref)) << "stopped at once and resumed differs from the unbroken run";
}

// `dustagg library` takes a stop signal between its growths too (measuring
// an aggregate's stages, writing it): it stops before the next aggregate,
// exit status 3, and the same command makes the same library. Here the
// signal is pending at the start, so it stops before the first aggregate it
// would grow (aggregate 1 there already); before, it stayed pending and the
// library was grown to the end.
TEST(CliStopInside, LibraryStopsBetweenAggregatesAndGoesOnToTheSameLibrary) {
  TempDir dir("cli_lib_between");
  const std::string ref = dir.file("ref"), lib = dir.file("lib");
  CommandResult r = run_dustagg("library " + ref + " --count 3 --size 3 --seed 5 --quiet");
  ASSERT_EQ(r.rc, 0) << r.out;
  r = run_dustagg("library " + lib + " --count 3 --size 3 --seed 5 --quiet --only 1");
  ASSERT_EQ(r.rc, 0) << r.out;
  r = testing::run_dustagg_with_pending(SIGTERM, {"library", lib, "--count", "3", "--size", "3", "--seed", "5"});
  ASSERT_EQ(r.rc, 3) << r.out;
  EXPECT_NE(r.out.find("exists, kept"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("stopped (SIGTERM) before aggregate 2 of 3 (0 put in " + lib +
                       " by this run): the same command grows those still missing"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(io::library_aggregate_path(lib, 1))) << r.out;
  EXPECT_FALSE(fs::exists(io::library_aggregate_path(lib, 1) + ".final.partial")) << "a growth was begun";
  r = run_dustagg("library " + lib + " --count 3 --size 3 --seed 5 --quiet");
  ASSERT_EQ(r.rc, 0) << r.out;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string a = io::library_aggregate_path(ref, k), b = io::library_aggregate_path(lib, k);
    EXPECT_EQ(read_bytes(b), read_bytes(a)) << "library aggregate " << k + 1 << " differs from the unbroken one";
  }
}

}  // namespace
}  // namespace dustagg
