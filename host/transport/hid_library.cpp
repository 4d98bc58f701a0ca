#include "transport/hid_library.h"

#include <hidapi.h>

#include <mutex>

#include "transport/transport.h"
#include "transport/wide_string.h"

namespace radbake {

void ensure_hidapi_started() {
  static std::once_flag once;
  static int result = -1;
  std::call_once(once, [] { result = hid_init(); });
  if (result != 0) throw TransportError(TransportError::Kind::io, "hid: hid_init failed: " + wide_to_utf8(hid_error(nullptr)));
}

}  // namespace radbake
