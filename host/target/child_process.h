// A child process with chosen standard streams, ended (politely, then firmly) when destroyed.
// The emulator board runs as one, whichever link it serves, and QEMU. It also ends with radbake on
// every other exit path: a stop signal kills it (io/interruption.h), and so does the parent-death
// signal (SIGKILL) when radbake dies outright. That signal comes when the *thread* that started
// the child ends: start children from a thread that outlives them (the main thread does).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace radbake {

class ChildProcess {
 public:
  // Starts path with args; stdin/stdout/stderr of the child become the given descriptors (-1:
  // inherit). Throws TransportError(not_found) when it cannot be started, Interrupted once a stop
  // was asked for.
  ChildProcess(const std::string& path, const std::vector<std::string>& args, int in_fd, int out_fd, int err_fd);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  // SIGKILL now and reap, as a crash would.
  void kill();
  // Waits up to `milliseconds` for the child to exit by itself, then kills it.
  void finish(int milliseconds);

 private:
  pid_t pid_ = -1;
};

}  // namespace radbake
