#include "loopback_listener.h"

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>

namespace radbake::emulator {

LoopbackListener listen_on_loopback(int port) {
  LoopbackListener l;
  l.fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (l.fd < 0) return l;
  const int yes = 1;
  ::setsockopt(l.fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  socklen_t length = sizeof address;
  if (::bind(l.fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || ::listen(l.fd, 1) != 0 ||
      ::getsockname(l.fd, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    ::close(l.fd);
    l.fd = -1;
    return l;
  }
  l.port = ntohs(address.sin_port);
  return l;
}

int accept_peer(LoopbackListener& listener) {
  const int connection = ::accept4(listener.fd, nullptr, nullptr, SOCK_CLOEXEC);
  ::close(listener.fd);
  listener.fd = -1;
  if (connection < 0) return -1;
  const int yes = 1;
  ::setsockopt(connection, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
  return connection;
}

}  // namespace radbake::emulator
