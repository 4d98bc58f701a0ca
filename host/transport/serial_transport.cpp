#include "transport/serial_transport.h"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <termios.h>

#include <cerrno>
#include <stdexcept>

#include "transport/posix_errors.h"

namespace radbake {
namespace {

constexpr std::string_view permission_hint =
    "join the dialout group (sudo usermod -aG dialout $USER, then log in again) or install "
    "boards/udev/60-radbake.rules";

speed_t baud_constant(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 2000000: return B2000000;
    case 3000000: return B3000000;
    case 4000000: return B4000000;
    default: throw std::invalid_argument("serial: unsupported baud rate " + std::to_string(baud));
  }
}

UniqueFd open_tty(const std::string& path, const std::string& target, const SerialOptions& options) {
  const speed_t speed = baud_constant(options.baud);
  // O_NONBLOCK: open() must not wait for carrier detect on a real UART, and reads and writes are
  // bounded by poll() instead. O_NOCTTY: a target must never become our controlling terminal
  // (its hangup would send us SIGHUP). O_CLOEXEC: a child process must not inherit the port.
  UniqueFd fd(::open(path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC | O_NONBLOCK));
  if (!fd) throw errno_error(errno, LinkPhase::opening, target, "open", permission_hint);
  termios tio{};
  if (::tcgetattr(fd.get(), &tio) != 0) {
    if (errno == ENOTTY) throw TransportError(TransportError::Kind::io, target + ": not a terminal device");
    throw errno_error(errno, LinkPhase::opening, target, "tcgetattr");
  }
  // Exclusive, once we know it is a tty: further open()s fail with EBUSY, so no second program
  // can interleave bytes with ours. Root is exempt, so it is a courtesy, not a security measure.
  if (::ioctl(fd.get(), TIOCEXCL) != 0) throw errno_error(errno, LinkPhase::opening, target, "ioctl(TIOCEXCL)");

  // Raw: no line editing, no echo, no CR/LF translation, no signals on ^C, 8 data bits.
  ::cfmakeraw(&tio);
  tio.c_cflag &= ~static_cast<tcflag_t>(PARENB | CSTOPB | CSIZE | CRTSCTS);
  tio.c_cflag |= CS8 | CLOCAL | CREAD;  // 8N1; CLOCAL: ignore modem lines
  // No software flow control either: XON/XOFF are ordinary bytes in a binary stream.
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  // VMIN = VTIME = 0: read() returns at once with what is there; poll() does the waiting.
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(fd.get(), TCSANOW, &tio) != 0) throw errno_error(errno, LinkPhase::opening, target, "tcsetattr");
  // Bytes left over from an earlier session would be mistaken for replies to this one.
  ::tcflush(fd.get(), TCIOFLUSH);
  return fd;
}

}  // namespace

SerialTransport::SerialTransport(const SerialTarget& target, SerialOptions options)
    : target_(target),
      stream_(open_tty(target.device, format_target(target), options), FdStream::Kind::tty, format_target(target),
              options.write_timeout) {}

std::string SerialTransport::describe() const { return format_target(target_); }

void SerialTransport::write(std::span<const std::uint8_t> bytes) { stream_.write_all(bytes); }

std::size_t SerialTransport::read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) {
  return stream_.read_some(out, timeout);
}

}  // namespace radbake
