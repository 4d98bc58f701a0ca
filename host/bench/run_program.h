// Runs a program to its end, its stdout and stderr into a log file, and returns how it ended and what
// it used (wait4's rusage: the child's own peak memory, not the caller's).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace radbake::bench {

struct ProgramRun {
  bool exited = false;    // false: killed by a signal
  int exit_code = 0;      // when exited
  int signal = 0;         // when not
  long peak_rss_kib = 0;  // ru_maxrss (KiB on Linux)
  bool ok() const { return exited && exit_code == 0; }
  std::string describe() const;  // "exit 3", "signal 9"
};

// args[0] is the program's path. Throws std::runtime_error naming the program when it cannot start.
ProgramRun run_program(const std::vector<std::string>& args, const std::filesystem::path& log);

}  // namespace radbake::bench
