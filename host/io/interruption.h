// A stop asked for by a signal (SIGTERM, SIGINT, SIGHUP), and the child processes it must take
// with it. The handler does only async-signal-safe work: it records the signal and SIGKILLs the
// registered children; it removes nothing. The main path notices (throw_if_interrupted at its
// stage boundaries, progress reports and link waits; a dead child's closed link too), unwinds by
// throwing Interrupted so RAII removes the staging folder and reaps the children, and the CLI
// then re-raises the signal with its default action, so the exit status says which signal.
#pragma once

#include <sys/types.h>

#include <stdexcept>

namespace radbake {

// Thrown where the main path notices a stop request. Not a TransportError: nothing that retries a
// link catches it.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

// The signal that asked for a stop, or 0.
int stop_signal();
// Throws Interrupted when a stop was asked for.
void throw_if_interrupted();
// "SIGTERM", "SIGINT", "SIGHUP" (or "signal N").
const char* signal_name(int signal);

// Installs the handler for SIGTERM, SIGINT and SIGHUP (the CLI does, once, in main). A second
// signal while stopping ends the process at once by that signal (the children are already
// killed; the next bake into the folder reclaims its staging folder).
void install_stop_handlers();
// Ends the process by `signal` with its default action (the CLI's last step after a stop).
[[noreturn]] void reraise(int signal);

// The child processes a stop kills (ChildProcess registers each one it starts). Register with
// the stop signals blocked around fork, so a signal cannot fall between the fork and the
// registration; unregister before reaping, so the handler never kills a reused pid.
// False when the table (64 children at once) is full.
bool register_child(pid_t pid);
void unregister_child(pid_t pid);

// For tests: records a stop as the handler would, without a signal (0 clears it).
void set_stop_signal_for_testing(int signal);

}  // namespace radbake
