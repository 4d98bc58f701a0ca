#include "bench/run_program.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "io/interruption.h"

extern char** environ;

namespace radbake::bench {

std::string ProgramRun::describe() const {
  return exited ? "exit " + std::to_string(exit_code) : "signal " + std::to_string(signal);
}

ProgramRun run_program(const std::vector<std::string>& args, const std::filesystem::path& log) {
  if (args.empty()) throw std::invalid_argument("run_program: no program");
  std::vector<std::string> text = args;
  std::vector<char*> argv;
  for (std::string& a : text) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw std::runtime_error("cannot start " + args[0] + ": " + std::strerror(spawned));
  // A stop signal kills it with the rest of radbake's children (io/interruption.h); a stop asked
  // for before it was registered, here.
  register_child(pid);  // a full table (64 at once) only leaves it unregistered
  if (stop_signal()) ::kill(pid, SIGKILL);

  // Seen ended first (WNOWAIT), unregistered, then reaped: the handler never kills a reused pid.
  siginfo_t info{};
  while (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOWAIT) < 0 && errno == EINTR) {
  }
  unregister_child(pid);
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0)
    if (errno != EINTR) throw std::runtime_error("waiting for " + args[0] + ": " + std::strerror(errno));
  throw_if_interrupted();
  ProgramRun run;
  run.exited = WIFEXITED(status);
  run.exit_code = run.exited ? WEXITSTATUS(status) : 0;
  run.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  run.peak_rss_kib = usage.ru_maxrss;
  return run;
}

}  // namespace radbake::bench
