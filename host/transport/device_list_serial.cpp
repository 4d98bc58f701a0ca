// The tty part of the device listing: ttys whose USB device has the project's VID:PID, found
// through sysfs (/sys/class/tty/NAME/device leads into the USB device's tree).
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <optional>

#include "transport/device_list.h"
#include "transport/target_spec.h"

namespace radbake {
namespace {

namespace fs = std::filesystem;

std::string read_attribute(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line;
}

std::optional<std::uint16_t> read_hex_attribute(const fs::path& file) {
  const std::string text = read_attribute(file);
  unsigned value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value, 16);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || value > 0xFFFF) return std::nullopt;
  return static_cast<std::uint16_t>(value);
}

// The USB device directory above a tty's device link: the interface for ttyACM (cdc-acm binds
// to the interface), one level more for ttyUSB (usb-serial adds a port device). Found by walking
// up to the first directory with idVendor rather than by a fixed number of "..".
std::optional<fs::path> usb_device_dir(const fs::path& tty_entry) {
  std::error_code ec;
  fs::path dir = fs::canonical(tty_entry / "device", ec);
  if (ec) return std::nullopt;  // virtual ttys (console, pts, ttyN) have no device
  for (int level = 0; level < 4 && !dir.empty() && dir != dir.root_path(); ++level) {
    if (fs::exists(dir / "idVendor", ec) && fs::exists(dir / "idProduct", ec)) return dir;
    dir = dir.parent_path();
  }
  return std::nullopt;
}

}  // namespace

void list_serial_ports(const DeviceListOptions& options, DeviceListing& listing) {
  const fs::path class_dir = options.sysfs_root / "class" / "tty";
  std::error_code ec;
  fs::directory_iterator entries(class_dir, ec);
  if (ec) {
    // No sysfs (a container, another OS): nothing to list, but say why.
    listing.warnings.push_back("serial: cannot read " + class_dir.string() + ": " + ec.message());
    return;
  }
  for (; entries != fs::directory_iterator(); entries.increment(ec)) {
    if (ec) break;
    const fs::directory_entry& entry = *entries;
    const std::string name = entry.path().filename().string();
    const auto device_dir = usb_device_dir(entry.path());
    if (!device_dir) continue;
    const auto vid = read_hex_attribute(*device_dir / "idVendor");
    const auto pid = read_hex_attribute(*device_dir / "idProduct");
    if (!vid || !pid) continue;
    const UsbId id{*vid, *pid};
    if (std::find(options.ids.begin(), options.ids.end(), id) == options.ids.end()) continue;

    DeviceCandidate candidate;
    candidate.transport = DeviceTransport::serial;
    candidate.vid = id.vid;
    candidate.pid = id.pid;
    candidate.serial = read_attribute(*device_dir / "serial");
    candidate.manufacturer = read_attribute(*device_dir / "manufacturer");
    candidate.product = read_attribute(*device_dir / "product");
    candidate.path = (options.dev_root / name).string();
    candidate.target = format_target(SerialTarget{candidate.path});
    // access(), not open(): opening a tty raises DTR, and some boards reset on that.
    const int error_number = ::access(candidate.path.c_str(), R_OK | W_OK) == 0 ? 0 : errno;
    candidate.openable = error_number == 0;
    if (error_number == EACCES || error_number == EPERM)
      candidate.problem = "permission denied: join the dialout group or install boards/udev/60-radbake.rules";
    else if (error_number != 0) candidate.problem = "cannot open " + candidate.path + ": " + std::strerror(error_number);
    listing.devices.push_back(std::move(candidate));
  }
}

}  // namespace radbake
