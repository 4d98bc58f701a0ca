#include "target/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "io/interruption.h"
#include "transport/transport.h"

extern char** environ;

namespace radbake {
namespace {

sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : {SIGTERM, SIGINT, SIGHUP}) sigaddset(&set, s);
  return set;
}

// In the child between fork and exec: async-signal-safe calls only (the parent may have threads).
void become_stdio(int fd, int target) {
  if (fd < 0) return;
  if (fd == target) ::fcntl(fd, F_SETFD, 0);  // already there: only keep it open across exec
  else ::dup2(fd, target);
}

[[noreturn]] void exec_child(pid_t parent, const char* path, char* const* argv, int in_fd, int out_fd, int err_fd,
                             const sigset_t& mask, int report_fd) {
  // Ends with the parent, even by SIGKILL. Set after the fork, so re-checked: a parent that died
  // before prctl has already reparented us and the signal would never come.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);
  become_stdio(in_fd, STDIN_FILENO);
  become_stdio(out_fd, STDOUT_FILENO);
  become_stdio(err_fd, STDERR_FILENO);
  // The parent's stop handler must not run here (its table names our siblings): default
  // actions, then the parent's signal mask as it was before the fork.
  struct sigaction action {};
  action.sa_handler = SIG_DFL;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGTERM, SIGINT, SIGHUP}) ::sigaction(s, &action, nullptr);
  ::pthread_sigmask(SIG_SETMASK, &mask, nullptr);
  ::execve(path, argv, environ);
  const int why = errno;
  [[maybe_unused]] const ssize_t ignored = ::write(report_fd, &why, sizeof why);
  ::_exit(127);
}

void reap(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
}

}  // namespace

ChildProcess::ChildProcess(const std::string& path, const std::vector<std::string>& args, int in_fd, int out_fd, int err_fd) {
  if (::access(path.c_str(), X_OK) != 0)
    throw TransportError(TransportError::Kind::not_found,
                         path + " is not an executable (build the release preset, or set RADBAKE_EMULATOR)");
  throw_if_interrupted();  // no new child once a stop is asked for
  std::vector<std::string> strings{path};
  strings.insert(strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : strings) argv.push_back(a.data());
  argv.push_back(nullptr);
  int report[2];  // the exec's errno when it fails; closed by a successful exec (O_CLOEXEC)
  if (::pipe2(report, O_CLOEXEC) != 0)
    throw TransportError(TransportError::Kind::io, "cannot start " + path + ": pipe: " + std::strerror(errno));

  // Stop signals blocked in this thread from the fork to the registration: one that arrives in
  // between is delivered after, when the handler can kill the child. (Another thread may take it
  // meanwhile: the check of stop_signal() after the registration covers that.)
  const sigset_t stops = stop_signals();
  sigset_t saved;
  ::pthread_sigmask(SIG_BLOCK, &stops, &saved);
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ == 0) exec_child(parent, path.c_str(), argv.data(), in_fd, out_fd, err_fd, saved, report[1]);
  const int fork_error = errno;
  const bool registered = pid_ > 0 && register_child(pid_);
  ::pthread_sigmask(SIG_SETMASK, &saved, nullptr);
  ::close(report[1]);
  std::string failure;
  if (pid_ < 0) failure = std::string("fork: ") + std::strerror(fork_error);
  else if (!registered) failure = "too many child processes at once";
  else if (const int s = stop_signal()) failure = std::string("stopped by ") + signal_name(s);
  if (failure.empty()) {
    int exec_error = 0;
    ssize_t n;
    while ((n = ::read(report[0], &exec_error, sizeof exec_error)) < 0 && errno == EINTR) {
    }
    if (n == static_cast<ssize_t>(sizeof exec_error)) failure = std::strerror(exec_error);
  }
  ::close(report[0]);
  if (!failure.empty()) {
    if (pid_ > 0) {
      unregister_child(pid_);
      ::kill(pid_, SIGKILL);
      reap(pid_);
    }
    pid_ = -1;
    throw_if_interrupted();
    throw TransportError(TransportError::Kind::not_found, "cannot start " + path + ": " + failure);
  }
}

ChildProcess::~ChildProcess() { finish(500); }

void ChildProcess::kill() {
  if (pid_ <= 0) return;
  unregister_child(pid_);  // before the reap: the stop handler must never kill a pid reused since
  ::kill(pid_, SIGKILL);
  reap(pid_);
  pid_ = -1;
}

void ChildProcess::finish(int milliseconds) {
  if (pid_ <= 0) return;
  for (int waited = 0; waited < milliseconds; waited += 10) {
    siginfo_t info{};
    // WNOWAIT: see the exit without reaping, so the pid stays ours until it is unregistered.
    if (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid_) break;
    ::usleep(10'000);
  }
  kill();  // SIGKILL of an exited child does nothing; the reap is the same
}

}  // namespace radbake
