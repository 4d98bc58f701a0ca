#include "pico_harness.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <utility>

namespace radbake::testing {
namespace {

const std::string kScript = std::string(RADBAKE_RP2040JS_DIR) + "/pico.mjs";

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q.append("'\\''");
    else q.push_back(c);
  }
  q.push_back('\'');
  return q;
}

// The number after "NAME: " when `line` is that announcement.
bool port_of(const std::string& line, const std::string& name, std::uint16_t& port) {
  const std::string prefix = name + ": ";
  if (line.rfind(prefix, 0) != 0) return false;
  port = static_cast<std::uint16_t>(std::stoul(line.substr(prefix.size())));
  return true;
}

}  // namespace

std::string pico_image_path() {
  const char* env = std::getenv("RADBAKE_QEMU_IMAGES_DIR");
  const std::string dir = env && *env ? env : RADBAKE_PICO_IMAGES_DIR;
  return dir + "/rp2040-pico/boards/rp2040-pico/radbake-rp2040-pico.uf2";
}

std::string pico_harness_missing() {
  if (std::string(RADBAKE_NODE).empty())
    return "node was not found when the build was configured, so rp2040js cannot run (Debian: apt-get install nodejs npm, "
           "then scripts/setup, then re-run cmake)";
  if (!std::filesystem::exists(std::string(RADBAKE_RP2040JS_DIR) + "/node_modules/rp2040js/package.json"))
    return std::string("rp2040js is not installed in ") + RADBAKE_RP2040JS_DIR + ": run scripts/setup";
  if (::access(pico_image_path().c_str(), R_OK) != 0)
    return "no Pico image at " + pico_image_path() +
           " (scripts/build rp2040-pico, or point RADBAKE_QEMU_IMAGES_DIR at the cross builds)";
  return "";
}

HarnessRun run_pico_harness(const std::vector<std::string>& args, const std::string& image) {
  std::string command = quoted(RADBAKE_NODE) + " " + quoted(kScript) + " " + quoted(image);
  for (const std::string& a : args) command.append(" ").append(quoted(a));
  command.append(" 2>&1");
  HarnessRun run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return run;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) run.output.append(buffer, n);
  const int status = ::pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

PicoHarness::PicoHarness(const std::vector<std::string>& args) {
  int err[2];
  if (::pipe2(err, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  std::vector<std::string> argv{kScript, pico_image_path()};
  argv.insert(argv.end(), args.begin(), args.end());
  const int null_in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  try {
    child_ = std::make_unique<ChildProcess>(RADBAKE_NODE, argv, null_in, -1, err[1]);
  } catch (...) {
    ::close(null_in);
    ::close(err[0]);
    ::close(err[1]);
    throw;
  }
  ::close(null_in);
  ::close(err[1]);
  stderr_ = err[0];
  std::string said;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  while (bulk_port_ == 0 || hid_port_ == 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    const std::string line = left.count() > 0 ? read_line(static_cast<int>(left.count())) : std::string();
    if (line.empty()) {
      ::close(stderr_);
      child_.reset();
      throw std::runtime_error("the rp2040js harness ended or fell silent before announcing its ports; it said:\n" + said);
    }
    said += line + "\n";
    if (line.rfind("usb: ", 0) == 0) usb_ = line;
    port_of(line, "bulk", bulk_port_);
    port_of(line, "hid", hid_port_);
  }
  std::cout << said;
}

PicoHarness::~PicoHarness() {
  ::kill(child_->pid(), SIGTERM);  // it prints what it ran, then exits
  child_->finish(10'000);
  for (std::string line; !(line = read_line(1000)).empty();) std::cout << line << "\n";
  ::close(stderr_);
}

// One line of the harness's stderr without its newline; "" at its end or after timeout_ms.
std::string PicoHarness::read_line(int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    const std::size_t end = buffered_.find('\n');
    if (end != std::string::npos) {
      std::string line = buffered_.substr(0, end);
      buffered_.erase(0, end + 1);
      return line;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return "";
    pollfd p{stderr_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) return "";
    char chunk[4096];
    const ssize_t n = ::read(stderr_, chunk, sizeof chunk);
    if (n <= 0) return std::exchange(buffered_, std::string());
    buffered_.append(chunk, static_cast<std::size_t>(n));
  }
}

}  // namespace radbake::testing
