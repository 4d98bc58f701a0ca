#include "transport/posix_errors.h"

#include <cerrno>
#include <cstring>

namespace radbake {

TransportError::Kind errno_kind(int error_number, LinkPhase phase) {
  using Kind = TransportError::Kind;
  switch (error_number) {
    case EACCES:
    case EPERM: return Kind::permission;
    // Nothing at that path, a node whose driver has no device behind it, or (TCP) nothing
    // listening on the port: all "there is no such target" while opening.
    case ENOENT:
    case ENODEV:
    case ENXIO:
    case ECONNREFUSED: return phase == LinkPhase::opening ? Kind::not_found : Kind::gone;
    // A tty whose device was unplugged or whose pty master closed answers EIO; a socket whose
    // peer went away answers EPIPE or ECONNRESET.
    case EIO:
    case EPIPE:
    case ECONNRESET:
    case ECONNABORTED:
    case ENOTCONN:
    case ESHUTDOWN: return phase == LinkPhase::open ? Kind::gone : Kind::io;
    default: return Kind::io;
  }
}

TransportError errno_error(int error_number, LinkPhase phase, std::string_view target, std::string_view operation,
                           std::string_view permission_hint) {
  const TransportError::Kind kind = errno_kind(error_number, phase);
  std::string message = std::string(target) + ": " + std::string(operation) + ": " + std::strerror(error_number);
  if (kind == TransportError::Kind::permission && !permission_hint.empty()) message += " (" + std::string(permission_hint) + ")";
  if (error_number == EBUSY)
    message +=
        " (another program holds it exclusively; close it, or stop ModemManager if it is "
        "probing the port)";
  if (kind == TransportError::Kind::gone) message += " (the device went away)";
  return TransportError(kind, message);
}

}  // namespace radbake
