#include "target/child_process.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>

#include "transport/transport.h"

extern char** environ;

namespace radbake {

ChildProcess::ChildProcess(const std::string& path, const std::vector<std::string>& args, int in_fd, int out_fd, int err_fd) {
  if (::access(path.c_str(), X_OK) != 0)
    throw TransportError(TransportError::Kind::not_found,
                         path + " is not an executable (build the release preset, or set RADBAKE_EMULATOR)");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (in_fd >= 0) posix_spawn_file_actions_adddup2(&actions, in_fd, STDIN_FILENO);
  if (out_fd >= 0) posix_spawn_file_actions_adddup2(&actions, out_fd, STDOUT_FILENO);
  if (err_fd >= 0) posix_spawn_file_actions_adddup2(&actions, err_fd, STDERR_FILENO);
  std::vector<std::string> strings{path};
  strings.insert(strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : strings) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = ::posix_spawn(&pid_, path.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    pid_ = -1;
    throw TransportError(TransportError::Kind::not_found, "cannot start " + path + ": " + std::strerror(rc));
  }
}

ChildProcess::~ChildProcess() { finish(500); }

void ChildProcess::kill() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
}

void ChildProcess::finish(int milliseconds) {
  if (pid_ <= 0) return;
  int status = 0;
  for (int waited = 0; waited < milliseconds; waited += 10) {
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      return;
    }
    ::usleep(10'000);
  }
  kill();
}

}  // namespace radbake
