// hidapi failures → TransportError. hidapi says only "-1" and a message; errno and whether the
// hidraw node still exists say the rest, so the decision is one pure, tested function.
#pragma once

#include <string>
#include <string_view>

#include "transport/transport.h"

namespace radbake {

inline constexpr std::string_view hid_permission_hint =
    "permission denied: install boards/udev/60-radbake.rules (its hidraw rule), then replug the "
    "board";

enum class HidOperation { open, read, write };

// open: a missing node is not_found, else errno decides (EACCES → permission, ...).
// read/write: a missing node, hidapi's "device disconnected" message, or an errno that means the
// device went away (EIO, ENODEV, EPIPE, ...) is gone; anything else io.
TransportError::Kind hid_failure_kind(HidOperation operation, int error_number, std::string_view hidapi_message,
                                      bool node_exists);

TransportError hid_failure(HidOperation operation, int error_number, std::string_view hidapi_message, bool node_exists,
                           std::string_view target, std::string_view path);

// errno of opening `path` read-write (0 when it opens). hid_open_path does not keep errno
// intact, so after it fails the transport asks the kernel once more, the same way.
int probe_open_errno(const std::string& path);

}  // namespace radbake
