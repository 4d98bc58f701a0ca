#include "transport/open_transport.h"

#include <stdexcept>

#include "transport/hid_transport.h"
#include "transport/serial_transport.h"
#include "transport/tcp_transport.h"
#include "transport/usb_transport.h"

namespace radbake {

std::unique_ptr<Transport> open_device_transport(const TargetSpec& target) {
  struct Opener {
    std::unique_ptr<Transport> operator()(const EmulatorTarget&) const {
      throw std::invalid_argument("--target emulator: the emulator is started by its board, not opened as a device");
    }
    std::unique_ptr<Transport> operator()(const QemuTarget& t) const {
      throw std::invalid_argument(
          "--target qemu:" + t.board +
          ": a QEMU board is started by its launcher (host/target/qemu_target.h), not opened as a device");
    }
    std::unique_ptr<Transport> operator()(const SerialTarget& t) const { return std::make_unique<SerialTransport>(t); }
    std::unique_ptr<Transport> operator()(const TcpTarget& t) const { return std::make_unique<TcpTransport>(t); }
    std::unique_ptr<Transport> operator()(const UsbTarget& t) const { return std::make_unique<UsbTransport>(t); }
    std::unique_ptr<Transport> operator()(const HidTarget& t) const { return std::make_unique<HidTransport>(t); }
  };
  return std::visit(Opener{}, target);
}

}  // namespace radbake
