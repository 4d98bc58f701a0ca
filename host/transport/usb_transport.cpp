#include "transport/usb_transport.h"

#include <libusb.h>

#include <algorithm>
#include <climits>
#include <stdexcept>

#include "transport/deadline.h"
#include "transport/usb_context.h"
#include "transport/usb_errors.h"
#include "transport/usb_strings.h"

namespace radbake {

struct UsbTransport::Device {
  UsbContext context;
  libusb_device_handle* handle = nullptr;
  int claimed_interface = -1;

  Device() = default;
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;
  ~Device() {
    // Releasing lets libusb re-attach the kernel driver it detached (auto-detach).
    if (claimed_interface >= 0) libusb_release_interface(handle, claimed_interface);
    if (handle != nullptr) libusb_close(handle);
  }
};

namespace {

struct DeviceListDeleter {
  void operator()(libusb_device** list) const { libusb_free_device_list(list, 1); }
};
struct ConfigDeleter {
  void operator()(libusb_config_descriptor* config) const { libusb_free_config_descriptor(config); }
};

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += ", ";
    out += item.empty() ? "(none)" : item;
  }
  return out;
}

// Opens the one device that matches VID:PID (and the serial, when given). Several matches without
// a serial are refused: the protocol would otherwise talk to whichever board enumerated first.
libusb_device_handle* open_matching(libusb_context* context, const UsbTarget& target, const std::string& name,
                                    std::string& serial_out) {
  libusb_device** raw = nullptr;
  const ssize_t count = libusb_get_device_list(context, &raw);
  if (count < 0) throw usb_error(static_cast<int>(count), name, "list devices");
  const std::unique_ptr<libusb_device*, DeviceListDeleter> list(raw);

  int denied = 0;
  int last_error = LIBUSB_SUCCESS;
  std::vector<std::string> other_serials;
  std::vector<std::pair<libusb_device_handle*, std::string>> opened;
  for (ssize_t i = 0; i < count; ++i) {
    libusb_device_descriptor descriptor{};
    if (libusb_get_device_descriptor(list.get()[i], &descriptor) != LIBUSB_SUCCESS) continue;
    if (descriptor.idVendor != target.id.vid || descriptor.idProduct != target.id.pid) continue;
    libusb_device_handle* handle = nullptr;
    const int rc = libusb_open(list.get()[i], &handle);
    if (rc == LIBUSB_ERROR_ACCESS) ++denied;
    if (rc != LIBUSB_SUCCESS) {
      last_error = rc;
      continue;
    }
    std::string serial = usb_string_descriptor(handle, descriptor.iSerialNumber);
    if (target.serial && serial != *target.serial) {
      other_serials.push_back(std::move(serial));
      libusb_close(handle);
      continue;
    }
    opened.emplace_back(handle, std::move(serial));
  }

  const std::string id = format_usb_id(target.id);
  if (opened.size() > 1) {
    std::vector<std::string> serials;
    for (auto& [handle, serial] : opened) {
      serials.push_back(serial);
      libusb_close(handle);
    }
    throw std::invalid_argument(name + ": " + std::to_string(serials.size()) + " devices " + id + " are attached (serials " +
                                join(serials) + "); add the serial, e.g. usb:" + id + ":" + serials.front());
  }
  if (opened.size() == 1) {
    serial_out = opened.front().second;
    return opened.front().first;
  }
  if (denied > 0) throw usb_error(LIBUSB_ERROR_ACCESS, name, "open " + id);
  if (last_error != LIBUSB_SUCCESS) throw usb_error(last_error, name, "open " + id);
  if (target.serial && !other_serials.empty())
    throw TransportError(TransportError::Kind::not_found, name + ": no " + id + " device has serial '" + *target.serial +
                                                              "' (attached: " + join(other_serials) + ")");
  throw TransportError(TransportError::Kind::not_found, name + ": no USB device " + id + " is attached");
}

UsbBulkInterface find_link(libusb_device_handle* handle, const std::string& name) {
  libusb_config_descriptor* raw = nullptr;
  const int rc = libusb_get_active_config_descriptor(libusb_get_device(handle), &raw);
  if (rc != LIBUSB_SUCCESS) throw usb_error(rc, name, "read configuration descriptor");
  const std::unique_ptr<libusb_config_descriptor, ConfigDeleter> config(raw);
  const auto link = find_vendor_bulk_interface(*config);
  if (!link)
    throw TransportError(TransportError::Kind::not_found, name +
                                                              ": the device has no vendor-class (0xFF) interface with one bulk "
                                                              "IN and one bulk OUT endpoint (a HID-only firmware? try hid:)");
  return *link;
}

}  // namespace

UsbTransport::UsbTransport(const UsbTarget& target, UsbOptions options) : device_(std::make_unique<Device>()), options_(options) {
  const std::string name = format_target(target);
  std::string serial;
  device_->handle = open_matching(device_->context.get(), target, name, serial);
  description_ = format_target(UsbTarget{target.id, serial.empty() ? target.serial : serial});
  link_ = find_link(device_->handle, description_);

  // The vendor interface normally has no kernel driver; if one is bound (usbfs user, a driver
  // that matched by VID:PID) libusb detaches it for as long as we hold the interface. Platforms
  // without kernel drivers answer NOT_SUPPORTED, which is fine.
  libusb_set_auto_detach_kernel_driver(device_->handle, 1);
  const int claim = libusb_claim_interface(device_->handle, link_.interface_number);
  if (claim != LIBUSB_SUCCESS) throw usb_error(claim, description_, "claim interface " + std::to_string(link_.interface_number));
  device_->claimed_interface = link_.interface_number;
  if (link_.alt_setting != 0) {
    const int rc = libusb_set_interface_alt_setting(device_->handle, link_.interface_number, link_.alt_setting);
    if (rc != LIBUSB_SUCCESS) throw usb_error(rc, description_, "select alternate setting");
  }
  // 64 packets per IN transfer: a whole number of packets, so the device can never send more
  // than the buffer holds (which libusb would report as LIBUSB_ERROR_OVERFLOW and lose).
  receive_buffer_.resize(std::size_t{link_.max_packet_in} * 64);
}

UsbTransport::~UsbTransport() = default;

std::string UsbTransport::describe() const { return description_; }

// One bulk transfer; a stalled endpoint (LIBUSB_ERROR_PIPE) has its halt cleared and the
// transfer is tried once more, as libusb's documentation advises.
int UsbTransport::transfer(std::uint8_t endpoint, std::uint8_t* data, int length, unsigned timeout_ms, int& transferred) {
  transferred = 0;
  int rc = libusb_bulk_transfer(device_->handle, endpoint, data, length, &transferred, timeout_ms);
  if (rc == LIBUSB_ERROR_PIPE && transferred == 0) {
    const int cleared = libusb_clear_halt(device_->handle, endpoint);
    if (cleared != LIBUSB_SUCCESS) throw usb_error(cleared, description_, "clear halt");
    rc = libusb_bulk_transfer(device_->handle, endpoint, data, length, &transferred, timeout_ms);
  }
  return rc;
}

// Sends up to `length` bytes (0 for a zero-length packet); returns how many went. A timeout
// after some bytes went is progress, not failure: libusb splits long transfers, and
// `transferred` says how far it got.
std::size_t UsbTransport::send_some(const std::uint8_t* data, std::size_t length, std::size_t sent_before, std::size_t total,
                                    const Deadline& deadline) {
  int transferred = 0;
  // libusb takes a non-const buffer for both directions; it only reads an OUT buffer.
  const int rc = transfer(link_.endpoint_out, const_cast<std::uint8_t*>(data), static_cast<int>(length),
                          deadline.remaining_ms_at_least_one(), transferred);
  // Bytes that went are progress whatever the code says; an error that persists shows again on
  // the next transfer, which then has nothing to lose.
  if (rc == LIBUSB_SUCCESS || transferred > 0) return static_cast<std::size_t>(transferred);
  if (rc == LIBUSB_ERROR_TIMEOUT)
    throw TransportError(TransportError::Kind::io, description_ + ": bulk OUT timed out after " +
                                                       std::to_string(options_.write_timeout.count()) + " ms with " +
                                                       std::to_string(sent_before) + " of " + std::to_string(total) +
                                                       " bytes sent (the board is not reading)");
  throw usb_error(rc, description_, "bulk OUT");
}

void UsbTransport::write(std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) return;
  const Deadline deadline(options_.write_timeout);
  // Chunks are whole packets (except the last), 64 of them: large enough to fill USB frames,
  // small enough that a timeout reports progress.
  const std::size_t chunk = std::size_t{link_.max_packet_out} * 64;
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const std::size_t length = std::min(chunk, bytes.size() - sent);
    const std::size_t went = send_some(bytes.data() + sent, length, sent, bytes.size(), deadline);
    if (went == 0 && deadline.expired())
      throw TransportError(TransportError::Kind::io, description_ + ": bulk OUT made no progress");
    sent += went;
  }
  // A transfer that ends on a full packet is not over for the device until a short packet
  // comes: send a zero-length one so the last bytes are not held back waiting for more.
  if (bytes.size() % link_.max_packet_out == 0) send_some(bytes.data(), 0, sent, bytes.size(), deadline);
}

std::size_t UsbTransport::read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) {
  if (out.empty()) return 0;
  if (!pending_.empty()) return pending_.take(out);
  const Deadline deadline(timeout);
  for (;;) {
    int transferred = 0;
    const int rc = transfer(link_.endpoint_in, receive_buffer_.data(),
                            static_cast<int>(std::min<std::size_t>(receive_buffer_.size(), INT_MAX)),
                            deadline.remaining_ms_at_least_one(), transferred);
    // Bytes that arrived are data, whatever the code: a timeout with bytes means libusb finished
    // some packets of the transfer before time ran out (libusb documents checking `transferred`
    // on timeout), and an error that persists shows again on the next call.
    if (transferred > 0) return pending_.deliver({receive_buffer_.data(), static_cast<std::size_t>(transferred)}, out);
    if (rc != LIBUSB_SUCCESS && rc != LIBUSB_ERROR_TIMEOUT) throw usb_error(rc, description_, "bulk IN");
    if (rc == LIBUSB_ERROR_TIMEOUT || deadline.expired()) return 0;
    // A zero-length packet ends a transfer but carries no bytes: wait out the rest of the time.
  }
}

}  // namespace radbake
