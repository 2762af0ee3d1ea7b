#pragma once
// Runs the dustagg executable as a user would, capturing stdout+stderr; or
// starts it in the background (to signal or kill it while it runs).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace dustagg::testing {

struct CommandResult {
  int rc;
  std::string out;
};

inline CommandResult run_dustagg(const std::string& args) {
  const std::string cmd = std::string(DUSTAGG_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

// `dustagg ARGS...` as an argument vector.
inline std::vector<std::string> dustagg_argv(const std::vector<std::string>& args) {
  std::vector<std::string> all{DUSTAGG_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  return all;
}

// Pointers into ARGV's strings, null-terminated, for exec and posix_spawn
// (valid while ARGV lives unchanged).
inline std::vector<char*> c_argv(std::vector<std::string>& argv) {
  std::vector<char*> p;
  for (auto& a : argv) p.push_back(a.data());
  p.push_back(nullptr);
  return p;
}

// Runs `dustagg ARGS...` (stdout and stderr captured) with the signal sig
// blocked and already pending when it starts, as when the launcher had it
// blocked (a thread's mask is inherited) and it was sent before the run could
// take it. rc: the exit status, or 128 + the signal that ended it.
inline CommandResult run_dustagg_with_pending(int sig, const std::vector<std::string>& args) {
  std::vector<std::string> all = dustagg_argv(args);
  const std::vector<char*> argv = c_argv(all);
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error("no pipe");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot fork");
  if (pid == 0) {  // async-signal-safe calls only
    dup2(fd[1], 1);
    dup2(fd[1], 2);
    close(fd[0]);
    close(fd[1]);
    sigset_t s;
    sigemptyset(&s);
    sigaddset(&s, sig);
    sigprocmask(SIG_BLOCK, &s, nullptr);
    kill(getpid(), sig);  // pending, and so across execv
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(fd[1]);
  std::string out;
  std::array<char, 4096> buf{};
  for (ssize_t n; (n = read(fd[0], buf.data(), buf.size())) != 0;)
    if (n > 0) out.append(buf.data(), static_cast<std::size_t>(n));
    else if (errno != EINTR) break;
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return {WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status), out};
}

// Starts PROGRAM ARGS... (argv, PROGRAM looked up in PATH if it has no
// slash) without waiting, stdout to /dev/null and stderr to stderr_path, or,
// if stderr_fd >= 0, to that descriptor of this process (which stays open
// here); returns its pid (waitpid it).
inline pid_t spawn_program(std::vector<std::string> argv_all, const std::string& stderr_path = "/dev/null",
                           int stderr_fd = -1) {
  const std::vector<char*> argv = c_argv(argv_all);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  if (stderr_fd >= 0)
    posix_spawn_file_actions_adddup2(&fa, stderr_fd, 2);
  else
    posix_spawn_file_actions_addopen(&fa, 2, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start " + argv_all[0]);
  return pid;
}

// Starts `dustagg ARGS...` without waiting, stdout to /dev/null and stderr
// to stderr_path; returns its pid (waitpid it).
inline pid_t spawn_dustagg(const std::vector<std::string>& args, const std::string& stderr_path = "/dev/null") {
  return spawn_program(dustagg_argv(args), stderr_path);
}

// Freezes a spawned run (SIGSTOP) and waits until it is stopped: true, it
// waits frozen for SIGCONT or SIGKILL; false, it had ended before the stop
// (and is reaped now).
inline bool freeze(pid_t pid) {
  kill(pid, SIGSTOP);
  int status = 0;
  return !(waitpid(pid, &status, WUNTRACED) == pid && !WIFSTOPPED(status));
}

}  // namespace dustagg::testing
