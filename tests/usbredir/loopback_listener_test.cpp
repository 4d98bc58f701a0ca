// The emulator's loopback listener (boards/emulator/loopback_listener.h): the connection it
// accepts sends each write at once (TCP_NODELAY), which the HID path through QEMU's usb-redir
// depends on (without it every interrupt IN report waited for the peer's delayed ACK).
#include "loopback_listener.h"

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

namespace radbake::emulator {
namespace {

TEST(LoopbackListener, TheAcceptedConnectionHasNagleOff) {
  LoopbackListener listener = listen_on_loopback(0);
  ASSERT_GE(listener.fd, 0);
  ASSERT_GT(listener.port, 0);
  const int client = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<uint16_t>(listener.port));
  ASSERT_EQ(::connect(client, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  const int connection = accept_peer(listener);
  ASSERT_GE(connection, 0);
  EXPECT_EQ(listener.fd, -1);  // one peer: the listener is closed
  int nodelay = 0;
  socklen_t length = sizeof nodelay;
  ASSERT_EQ(::getsockopt(connection, IPPROTO_TCP, TCP_NODELAY, &nodelay, &length), 0);
  EXPECT_NE(nodelay, 0);
  ::close(connection);
  ::close(client);
}

}  // namespace
}  // namespace radbake::emulator
