#include "transport/tcp_transport.h"

#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "transport/deadline.h"
#include "transport/loopback.h"
#include "transport/posix_errors.h"

namespace radbake {
namespace {

struct AddrinfoDeleter {
  void operator()(addrinfo* list) const { ::freeaddrinfo(list); }
};

// One non-blocking connect, bounded by the deadline. Returns 0 or the errno it failed with.
int try_connect(const addrinfo& address, const Deadline& deadline, UniqueFd& out) {
  UniqueFd fd(::socket(address.ai_family, address.ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, address.ai_protocol));
  if (!fd) return errno;
  if (::connect(fd.get(), address.ai_addr, address.ai_addrlen) != 0) {
    if (errno != EINPROGRESS) return errno;
    pollfd p{fd.get(), POLLOUT, 0};
    int ready;
    do ready = ::poll(&p, 1, deadline.remaining_ms());
    while (ready < 0 && errno == EINTR);
    if (ready < 0) return errno;
    if (ready == 0) return ETIMEDOUT;
    int error = 0;
    socklen_t length = sizeof error;
    if (::getsockopt(fd.get(), SOL_SOCKET, SO_ERROR, &error, &length) != 0) return errno;
    if (error != 0) return error;
  }
  // Frames are small and answered one by one; Nagle's delay would cost a round trip each.
  const int one = 1;
  ::setsockopt(fd.get(), IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  out = std::move(fd);
  return 0;
}

UniqueFd connect_loopback(const TcpTarget& target, const std::string& name, const TcpOptions& options) {
  if (!is_loopback_host(target.host))
    throw std::invalid_argument(name + ": host '" + target.host + "' is not loopback (only 127.0.0.0/8, localhost and ::1)");
  // No AI_ADDRCONFIG: it hides 127.0.0.1 and ::1 on a machine whose only interface is loopback.
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_NUMERICSERV;
  // "[::1]" is the bracketed spelling of ::1; getaddrinfo wants it bare.
  std::string host = target.host;
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  addrinfo* raw = nullptr;
  const std::string port = std::to_string(target.port);
  const int gai = ::getaddrinfo(host.c_str(), port.c_str(), &hints, &raw);
  if (gai != 0)
    throw TransportError(TransportError::Kind::not_found,
                         name + ": cannot resolve '" + target.host + "': " + ::gai_strerror(gai));
  const std::unique_ptr<addrinfo, AddrinfoDeleter> list(raw);

  const Deadline deadline(options.connect_timeout);
  int last_error = 0;
  bool refused = false;
  for (const addrinfo* a = list.get(); a != nullptr; a = a->ai_next) {
    // Checked again after resolution: "localhost" comes from /etc/hosts, which could say anything.
    if (!is_loopback_address(a->ai_addr, a->ai_addrlen)) continue;
    UniqueFd fd;
    const int error = try_connect(*a, deadline, fd);
    if (error == 0) return fd;
    refused = refused || error == ECONNREFUSED;
    last_error = error;
  }
  if (refused)
    throw TransportError(TransportError::Kind::not_found, name +
                                                              ": nothing is listening there (connection refused); is the "
                                                              "emulator running in TCP mode on that port?");
  if (last_error == 0) throw std::invalid_argument(name + ": '" + target.host + "' resolved to no loopback address");
  if (last_error == ETIMEDOUT)
    throw TransportError(TransportError::Kind::io,
                         name + ": connect timed out after " + std::to_string(options.connect_timeout.count()) + " ms");
  throw errno_error(last_error, LinkPhase::opening, name, "connect");
}

}  // namespace

TcpTransport::TcpTransport(const TcpTarget& target, TcpOptions options)
    : target_(target),
      stream_(connect_loopback(target, format_target(target), options), FdStream::Kind::socket, format_target(target),
              options.write_timeout) {}

std::string TcpTransport::describe() const { return format_target(target_); }

void TcpTransport::write(std::span<const std::uint8_t> bytes) { stream_.write_all(bytes); }

std::size_t TcpTransport::read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) {
  return stream_.read_some(out, timeout);
}

}  // namespace radbake
