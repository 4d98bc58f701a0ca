#include "io/interruption.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <string>

namespace radbake {
namespace {

// Lock-free atomics only: the handler reads and writes them.
std::atomic<int> g_stop_signal{0};
constexpr int kMaxChildren = 64;
std::atomic<pid_t> g_children[kMaxChildren];
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<pid_t>::is_always_lock_free);

constexpr int kStopSignals[] = {SIGTERM, SIGINT, SIGHUP};

void kill_children() {
  for (auto& slot : g_children)
    if (const pid_t pid = slot.load(); pid > 0) ::kill(pid, SIGKILL);
}

void default_action(int signal) {
  struct sigaction action {};
  action.sa_handler = SIG_DFL;
  sigemptyset(&action.sa_mask);
  ::sigaction(signal, &action, nullptr);
}

extern "C" void on_stop_signal(int signal) {
  const int saved_errno = errno;
  int none = 0;
  if (!g_stop_signal.compare_exchange_strong(none, signal)) {
    // Asked twice: stop now, by this signal. kill and raise are async-signal-safe.
    kill_children();
    default_action(signal);
    ::raise(signal);
  }
  kill_children();  // the main path notices the closed links, or its next check, and unwinds
  errno = saved_errno;
}

}  // namespace

Interrupted::Interrupted(int signal) : std::runtime_error(std::string("stopped by ") + signal_name(signal)), signal_(signal) {}

int stop_signal() { return g_stop_signal.load(); }

void throw_if_interrupted() {
  if (const int s = g_stop_signal.load()) throw Interrupted(s);
}

const char* signal_name(int signal) {
  switch (signal) {
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
  }
}

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  for (int s : kStopSignals) sigaddset(&action.sa_mask, s);  // one handler at a time
  action.sa_flags = SA_RESTART;  // poll and the link's waits return early anyway; reads and writes carry on
  for (int s : kStopSignals) ::sigaction(s, &action, nullptr);
}

void reraise(int signal) {
  default_action(signal);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, signal);
  ::pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
  ::raise(signal);
  ::_exit(128 + signal);  // not reached for the stop signals, whose default action ends the process
}

bool register_child(pid_t pid) {
  for (auto& slot : g_children) {
    pid_t empty = 0;
    if (slot.compare_exchange_strong(empty, pid)) return true;
  }
  return false;
}

void unregister_child(pid_t pid) {
  for (auto& slot : g_children) {
    pid_t expected = pid;
    if (slot.compare_exchange_strong(expected, 0)) return;
  }
}

void set_stop_signal_for_testing(int signal) { g_stop_signal.store(signal); }

}  // namespace radbake
