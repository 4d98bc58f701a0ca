#include "target/emulator_transport.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <chrono>
#include <cstring>

extern char** environ;

namespace radbake {
namespace {

[[noreturn]] void fail(TransportError::Kind kind, const std::string& what) { throw TransportError(kind, "emulator: " + what); }

}  // namespace

std::string default_emulator_path() {
  if (const char* env = std::getenv("RADBAKE_EMULATOR"); env && *env) return env;
  return RADBAKE_EMULATOR_PATH;
}

EmulatorTransport::EmulatorTransport(std::vector<std::string> args, std::string path) : args_(std::move(args)) {
  int in[2], out[2];
  if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0) fail(TransportError::Kind::io, std::strerror(errno));
  to_child_ = in[1];
  from_child_ = out[0];
  try {
    child_ = std::make_unique<ChildProcess>(path, args_, in[0], out[1], -1);
  } catch (...) {
    for (int fd : {in[0], in[1], out[0], out[1]}) ::close(fd);
    throw;
  }
  ::close(in[0]);
  ::close(out[1]);
  ::signal(SIGPIPE, SIG_IGN);  // a vanished emulator is an error we report, not a signal that kills us
}

EmulatorTransport::~EmulatorTransport() {
  ::close(to_child_);  // EOF on its stdin: the emulator exits by itself
  ::close(from_child_);
  child_.reset();
}

std::string EmulatorTransport::describe() const {
  std::string s = "emulator";
  for (const auto& a : args_) s += " " + a;
  return s;
}

void EmulatorTransport::write(std::span<const std::uint8_t> bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(to_child_, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EPIPE) fail(TransportError::Kind::gone, "the emulator process has exited");
    if (n < 0) fail(TransportError::Kind::io, std::string("write: ") + std::strerror(errno));
    bytes = bytes.subspan(static_cast<std::size_t>(n));
  }
}

std::size_t EmulatorTransport::read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) {
  pollfd p{from_child_, POLLIN, 0};
  const int ready = ::poll(&p, 1, static_cast<int>(timeout.count()));
  if (ready < 0 && errno == EINTR) return 0;
  if (ready < 0) fail(TransportError::Kind::io, std::string("poll: ") + std::strerror(errno));
  if (ready == 0) return 0;
  const ssize_t n = ::read(from_child_, out.data(), out.size());
  if (n == 0) fail(TransportError::Kind::gone, "the emulator process has exited");
  if (n < 0) fail(TransportError::Kind::io, std::string("read: ") + std::strerror(errno));
  return static_cast<std::size_t>(n);
}

AnnouncedEmulator::AnnouncedEmulator(const std::string& link, std::vector<std::string> args, std::string path) {
  int err[2];
  if (::pipe2(err, O_CLOEXEC) != 0) fail(TransportError::Kind::io, std::strerror(errno));
  args.insert(args.begin(), {"--link", link});
  try {
    child_ = std::make_unique<ChildProcess>(path, args, -1, -1, err[1]);
  } catch (...) {
    ::close(err[0]);
    ::close(err[1]);
    throw;
  }
  ::close(err[1]);
  stderr_ = err[0];
  // The first line says where it listens; bounded by a deadline, not a hope.
  std::string line;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (line.find('\n') == std::string::npos) {
    pollfd p{stderr_, POLLIN, 0};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    char c[256];
    if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) <= 0) break;
    const ssize_t n = ::read(stderr_, c, sizeof c);
    if (n <= 0) break;
    line.append(c, static_cast<std::size_t>(n));
  }
  const auto colon = line.find(": ");
  const auto end = line.find('\n');
  if (colon == std::string::npos || end == std::string::npos)
    fail(TransportError::Kind::io, "did not announce its " + link + " link (said: '" + line + "')");
  where_ = line.substr(colon + 2, end - colon - 2);
}

AnnouncedEmulator::~AnnouncedEmulator() {
  child_.reset();
  if (stderr_ >= 0) ::close(stderr_);
}

}  // namespace radbake
