#include "transport/posix_errors.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <string>

#include "transport/deadline.h"
#include "transport/loopback.h"

#include <arpa/inet.h>
#include <netinet/in.h>

namespace radbake {
namespace {

using Kind = TransportError::Kind;

TEST(PosixErrors, OpeningMapsMissingToNotFoundAndDeniedToPermission) {
  EXPECT_EQ(errno_kind(ENOENT, LinkPhase::opening), Kind::not_found);
  EXPECT_EQ(errno_kind(ENODEV, LinkPhase::opening), Kind::not_found);
  EXPECT_EQ(errno_kind(ENXIO, LinkPhase::opening), Kind::not_found);
  EXPECT_EQ(errno_kind(ECONNREFUSED, LinkPhase::opening), Kind::not_found);
  EXPECT_EQ(errno_kind(EACCES, LinkPhase::opening), Kind::permission);
  EXPECT_EQ(errno_kind(EPERM, LinkPhase::opening), Kind::permission);
  EXPECT_EQ(errno_kind(EBUSY, LinkPhase::opening), Kind::io);
  EXPECT_EQ(errno_kind(EIO, LinkPhase::opening), Kind::io);
}

TEST(PosixErrors, OpenLinkMapsVanishingToGone) {
  for (int e : {EIO, ENODEV, ENXIO, EPIPE, ECONNRESET, ECONNABORTED, ENOTCONN, ESHUTDOWN})
    EXPECT_EQ(errno_kind(e, LinkPhase::open), Kind::gone) << e;
  EXPECT_EQ(errno_kind(EINVAL, LinkPhase::open), Kind::io);
  EXPECT_EQ(errno_kind(ENOSPC, LinkPhase::open), Kind::io);
}

TEST(PosixErrors, MessagesCarryTargetOperationAndHint) {
  const TransportError denied = errno_error(EACCES, LinkPhase::opening, "serial:/dev/ttyACM0", "open", "join the dialout group");
  EXPECT_EQ(denied.kind(), Kind::permission);
  const std::string message = denied.what();
  EXPECT_NE(message.find("serial:/dev/ttyACM0: open: Permission denied"), std::string::npos) << message;
  EXPECT_NE(message.find("dialout"), std::string::npos) << message;
  const TransportError busy = errno_error(EBUSY, LinkPhase::opening, "serial:/dev/ttyACM0", "open");
  EXPECT_NE(std::string(busy.what()).find("another program"), std::string::npos) << busy.what();
}

TEST(Loopback, HostNames) {
  for (const char* host : {"localhost", "LOCALHOST", "::1", "[::1]", "127.0.0.1", "127.255.255.254"})
    EXPECT_TRUE(is_loopback_host(host)) << host;
  for (const char* host : {"", "0.0.0.0", "128.0.0.1", "10.0.0.1", "192.168.0.1", "::", "::2", "127.1", "0x7f.0.0.1",
                           "localhost.example.com", "127.0.0.1.nip.io", "::ffff:10.0.0.1"})
    EXPECT_FALSE(is_loopback_host(host)) << host;
}

TEST(Loopback, SocketAddresses) {
  sockaddr_in v4{};
  v4.sin_family = AF_INET;
  inet_pton(AF_INET, "127.9.8.7", &v4.sin_addr);
  EXPECT_TRUE(is_loopback_address(reinterpret_cast<const sockaddr*>(&v4), sizeof v4));
  inet_pton(AF_INET, "192.0.2.1", &v4.sin_addr);
  EXPECT_FALSE(is_loopback_address(reinterpret_cast<const sockaddr*>(&v4), sizeof v4));
  sockaddr_in6 v6{};
  v6.sin6_family = AF_INET6;
  v6.sin6_addr = in6addr_loopback;
  EXPECT_TRUE(is_loopback_address(reinterpret_cast<const sockaddr*>(&v6), sizeof v6));
  EXPECT_FALSE(is_loopback_address(reinterpret_cast<const sockaddr*>(&v6), 4));  // truncated
  v6.sin6_addr = in6addr_any;
  EXPECT_FALSE(is_loopback_address(reinterpret_cast<const sockaddr*>(&v6), sizeof v6));
  EXPECT_FALSE(is_loopback_address(nullptr, 0));
}

TEST(Deadline, NeverNegativeAndAtLeastOneForLibusb) {
  const Deadline past(std::chrono::milliseconds(-5));
  EXPECT_TRUE(past.expired());
  EXPECT_EQ(past.remaining_ms(), 0);
  EXPECT_EQ(past.remaining_ms_at_least_one(), 1u);  // libusb reads 0 as "wait forever"
  const Deadline later(std::chrono::milliseconds(10000));
  EXPECT_FALSE(later.expired());
  EXPECT_GT(later.remaining_ms(), 9000);
  EXPECT_LE(later.remaining_ms(), 10000);
}

}  // namespace
}  // namespace radbake
