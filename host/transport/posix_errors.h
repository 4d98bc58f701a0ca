// errno → TransportError, for the transports built on file descriptors (tty, TCP, hidraw).
// One table, so "unplugged" means the same thing whichever link it happens on.
#pragma once

#include <string>
#include <string_view>

#include "transport/transport.h"

namespace radbake {

// The same errno means different things before and after a link is up: ENODEV from open() is
// "no such device", from read() on an open tty it is "it was unplugged".
enum class LinkPhase { opening, open };

TransportError::Kind errno_kind(int error_number, LinkPhase phase);

// "serial:/dev/ttyACM0: open: Permission denied — <hint>"; the hint is added for permission errors
// only (which group or udev rule fixes it) and for EBUSY (who holds the port).
TransportError errno_error(int error_number, LinkPhase phase, std::string_view target, std::string_view operation,
                           std::string_view permission_hint = {});

}  // namespace radbake
