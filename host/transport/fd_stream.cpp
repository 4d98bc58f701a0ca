#include "transport/fd_stream.h"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

#include "transport/deadline.h"
#include "transport/posix_errors.h"

namespace radbake {

FdStream::FdStream(UniqueFd fd, Kind kind, std::string target, std::chrono::milliseconds write_timeout)
    : fd_(std::move(fd)), kind_(kind), target_(std::move(target)), write_timeout_(write_timeout) {}

void FdStream::write_all(std::span<const std::uint8_t> bytes) {
  const Deadline deadline(write_timeout_);
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const std::uint8_t* data = bytes.data() + sent;
    const std::size_t left = bytes.size() - sent;
    const ssize_t n = kind_ == Kind::socket ? ::send(fd_.get(), data, left, MSG_NOSIGNAL) : ::write(fd_.get(), data, left);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) throw errno_error(errno, LinkPhase::open, target_, "write");
    // Full: wait until the other end takes bytes. A hangup here is reported by the next write.
    pollfd p{fd_.get(), POLLOUT, 0};
    const int ready = ::poll(&p, 1, deadline.remaining_ms());
    if (ready < 0 && errno != EINTR) throw errno_error(errno, LinkPhase::open, target_, "poll");
    if (ready == 0)
      throw TransportError(TransportError::Kind::io, target_ + ": write timed out after " +
                                                         std::to_string(write_timeout_.count()) + " ms with " +
                                                         std::to_string(sent) + " of " + std::to_string(bytes.size()) +
                                                         " bytes sent (the other end is not reading)");
  }
}

std::size_t FdStream::read_some(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) {
  if (out.empty()) return 0;
  const Deadline deadline(timeout);
  for (;;) {
    pollfd p{fd_.get(), POLLIN, 0};
    const int ready = ::poll(&p, 1, deadline.remaining_ms());
    if (ready < 0) {
      if (errno == EINTR) continue;
      throw errno_error(errno, LinkPhase::open, target_, "poll");
    }
    if (ready == 0) return 0;
    if (p.revents & POLLNVAL) throw TransportError(TransportError::Kind::io, target_ + ": descriptor is not open");
    // Read even when poll also says POLLHUP: bytes sent just before the other end closed are
    // still buffered and belong to the stream. Only a read that finds nothing reports the end.
    const ssize_t n = ::read(fd_.get(), out.data(), out.size());
    if (n > 0) return static_cast<std::size_t>(n);
    if (n == 0) throw TransportError(TransportError::Kind::gone, target_ + ": closed by the other end (end of file)");
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      if (p.revents & (POLLHUP | POLLERR)) throw TransportError(TransportError::Kind::gone, target_ + ": hung up");
      if (deadline.expired()) return 0;
      continue;  // readiness without data (possible on ttys): wait out the rest
    }
    throw errno_error(errno, LinkPhase::open, target_, "read");
  }
}

}  // namespace radbake
