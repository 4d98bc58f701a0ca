#include "target/qemu_target.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <sstream>
#include <stdexcept>

#include "transport/unique_fd.h"

namespace radbake {
namespace {

// Where boards/cortex-m-common/boot_parameters.h says the image reads its boot parameters.
constexpr unsigned kBootParametersAddress = 0x20000000u;

[[noreturn]] void fail(TransportError::Kind kind, const std::string& target, const std::string& what) {
  throw TransportError(kind, target + ": " + what);
}

// A path with a '/' as given, else the first executable of that name on PATH.
std::string find_executable(const std::string& name) {
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

// A listening socket on 127.0.0.1 with a port the kernel chose.
UniqueFd listen_on_loopback(const std::string& target, std::uint16_t* port) {
  // Close-on-exec: only its copy as QEMU's stdin (fd 0, which the chardev takes) reaches QEMU.
  UniqueFd fd(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  if (!fd) fail(TransportError::Kind::io, target, std::string("socket: ") + std::strerror(errno));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  if (::bind(fd.get(), reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || ::listen(fd.get(), 1) != 0 ||
      ::getsockname(fd.get(), reinterpret_cast<sockaddr*>(&address), &length) != 0)
    fail(TransportError::Kind::io, target, std::string("cannot listen on 127.0.0.1: ") + std::strerror(errno));
  *port = ntohs(address.sin_port);
  return fd;
}

std::string hex(std::uint32_t value) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "0x%08x", value);
  return buffer;
}

}  // namespace

const std::vector<QemuBoard>& qemu_boards() {
  static const std::vector<QemuBoard> boards{
      {"m3", "qemu-m3", "lm3s6965evb", "radbake-qemu-m3.elf", 50e6},                 // the LM3S6965's PLL, 200 MHz / 4
      {"microbit", "qemu-microbit", "microbit", "radbake-qemu-microbit.elf", 16e6},  // the nRF51's HFCLK
  };
  return boards;
}

const QemuBoard* find_qemu_board(std::string_view name) {
  for (const QemuBoard& board : qemu_boards())
    if (name == board.name) return &board;
  return nullptr;
}

double ticks_per_instruction(const QemuBoard& board, int shift) { return std::ldexp(board.core_clock_hz, shift) / 1e9; }

std::string qemu_image_path(const QemuBoard& board) {
  const char* env = std::getenv("RADBAKE_QEMU_IMAGES_DIR");
  const std::string dir = env && *env ? env : RADBAKE_QEMU_IMAGES_DIR;
  return dir + "/" + board.folder + "/boards/" + board.folder + "/" + board.image;
}

QemuMachine::QemuMachine(const QemuTarget& target, QemuOptions options) : board_(find_qemu_board(target.board)) {
  const std::string name = format_target(target);
  if (board_ == nullptr) {
    std::string known;
    for (const QemuBoard& b : qemu_boards()) known += (known.empty() ? "" : ", ") + std::string("qemu:") + b.name;
    throw std::invalid_argument("--target '" + name + "': no such QEMU board; known: " + known);
  }
  image_ = options.image.empty() ? qemu_image_path(*board_) : options.image;
  if (::access(image_.c_str(), R_OK) != 0)
    fail(TransportError::Kind::not_found, name,
         "no firmware image at " + image_ + " (build it: cmake --preset " + board_->folder + " && cmake --build --preset " +
             board_->folder + ", or point RADBAKE_QEMU_IMAGES_DIR at the cross builds)");
  const std::string qemu = find_executable(options.qemu);
  if (qemu.empty())
    fail(TransportError::Kind::not_found, name, options.qemu + " not found (install the Debian package qemu-system-arm)");

  std::uint16_t port = 0;
  UniqueFd listener = listen_on_loopback(name, &port);
  std::random_device entropy;
  std::uint32_t nonce = 0;
  while (nonce == 0) nonce = entropy();  // 0 would mean "no launcher wrote one"
  const bool counting = !options.counts_file.empty();
  command_ = {"-M",
              board_->machine,
              "-nodefaults",
              "-display",
              "none",
              "-monitor",
              "none",
              "-kernel",
              image_,
              "-chardev",
              "socket,id=link,fd=0,server=on,wait=on",
              "-serial",
              "chardev:link",
              "-device",
              "loader,addr=" + hex(kBootParametersAddress) + ",data=" + hex(nonce) + ",data-len=4",
              "-device",
              "loader,addr=" + hex(kBootParametersAddress + 4) + ",data=" + hex(counting ? 1 : 0) + ",data-len=4"};
  if (options.icount_shift) command_.insert(command_.end(), {"-icount", "shift=" + std::to_string(*options.icount_shift)});
  if (counting)
    command_.insert(command_.end(), {"-chardev", "file,id=counts,path=" + options.counts_file, "-semihosting-config",
                                     "enable=on,target=native,chardev=counts"});

  // QEMU's stderr goes to a file, not a pipe nobody drains: it is read only if QEMU fails.
  char stderr_path[] = "/tmp/radbake-qemu-XXXXXX";
  stderr_ = ::mkostemp(stderr_path, O_CLOEXEC);
  if (stderr_ < 0) fail(TransportError::Kind::io, name, std::string("mkstemp: ") + std::strerror(errno));
  ::unlink(stderr_path);  // still readable through the descriptor; gone when it is closed
  try {
    child_ = std::make_unique<ChildProcess>(qemu, command_, listener.get(), -1, stderr_);
    listener.reset();  // QEMU holds it now
    TcpOptions tcp;
    tcp.connect_timeout = options.start_timeout;
    link_ = std::make_unique<TcpTransport>(TcpTarget{"127.0.0.1", port}, tcp);
  } catch (...) {
    child_.reset();
    ::close(stderr_);
    throw;
  }
  command_.insert(command_.begin(), qemu);
}

QemuMachine::~QemuMachine() { kill(); }

void QemuMachine::kill() {
  link_.reset();
  if (child_) child_->kill();  // nothing to wait for: a bare-metal image never exits by itself
  child_.reset();
  if (stderr_ >= 0) ::close(stderr_);
  stderr_ = -1;
}

std::string QemuMachine::describe() const { return std::string("qemu:") + board_->name; }

void QemuMachine::write(std::span<const std::uint8_t> bytes) {
  if (!link_) fail(TransportError::Kind::gone, describe(), "QEMU has been stopped");
  link_->write(bytes);
}

std::size_t QemuMachine::read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) {
  if (!link_) fail(TransportError::Kind::gone, describe(), "QEMU has been stopped");
  try {
    return link_->read(out, timeout);
  } catch (const TransportError& e) {
    // The link closing means QEMU ended: say what it said, which is why.
    std::string said;
    if (stderr_ >= 0) {
      ::lseek(stderr_, 0, SEEK_SET);
      char buffer[2048];
      const ssize_t n = ::read(stderr_, buffer, sizeof buffer);
      if (n > 0) said.assign(buffer, static_cast<std::size_t>(n));
    }
    if (said.empty()) throw;
    throw TransportError(e.kind(), std::string(e.what()) + "; QEMU said: " + said);
  }
}

}  // namespace radbake
