#include "transport/hid_errors.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "transport/posix_errors.h"

namespace radbake {

TransportError::Kind hid_failure_kind(HidOperation operation, int error_number, std::string_view hidapi_message,
                                      bool node_exists) {
  using Kind = TransportError::Kind;
  if (operation == HidOperation::open) return node_exists ? errno_kind(error_number, LinkPhase::opening) : Kind::not_found;
  // hidapi's hidraw backend says "device disconnected" when poll() reports a hangup, and then
  // errno is stale; a vanished node settles it too.
  if (!node_exists || hidapi_message.find("disconnected") != std::string_view::npos) return Kind::gone;
  return errno_kind(error_number, LinkPhase::open);
}

TransportError hid_failure(HidOperation operation, int error_number, std::string_view hidapi_message, bool node_exists,
                           std::string_view target, std::string_view path) {
  const TransportError::Kind kind = hid_failure_kind(operation, error_number, hidapi_message, node_exists);
  static constexpr const char* names[] = {"open", "read", "write"};
  std::string message = std::string(target) + ": " + names[static_cast<int>(operation)] + " " + std::string(path) + ": " +
                        std::string(hidapi_message);
  if (error_number != 0) message += " (" + std::string(std::strerror(error_number)) + ")";
  if (kind == TransportError::Kind::permission) message += "; " + std::string(hid_permission_hint);
  if (kind == TransportError::Kind::gone) message += "; the board was unplugged or reset";
  if (kind == TransportError::Kind::not_found) message += "; the device node is gone";
  return TransportError(kind, message);
}

int probe_open_errno(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return errno;
  ::close(fd);
  return 0;
}

}  // namespace radbake
