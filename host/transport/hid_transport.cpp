#include "transport/hid_transport.h"

#include <hidapi.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

#include "radbake/protocol/hid_report.h"
#include "radbake/usb_identity.h"
#include "transport/deadline.h"
#include "transport/hid_library.h"
#include "transport/hid_reports.h"
#include "transport/wide_string.h"

namespace radbake {
namespace {

struct Candidate {
  std::string path;
  std::string serial;
  bool vendor_page = false;
};

struct EnumerationDeleter {
  void operator()(hid_device_info* list) const { hid_free_enumeration(list); }
};

bool node_exists(const std::string& path) { return ::access(path.c_str(), F_OK) == 0; }

// The one hidraw node to open. hidapi lists a device once per top-level collection, so the same
// path can appear several times; a board may also have a keyboard-like interface beside the
// vendor one, which is why the vendor usage page wins when present.
Candidate choose(const HidTarget& target, const std::string& name) {
  const std::unique_ptr<hid_device_info, EnumerationDeleter> list(hid_enumerate(target.id.vid, target.id.pid));
  std::map<std::string, Candidate> by_path;
  std::vector<std::string> other_serials;
  for (const hid_device_info* info = list.get(); info != nullptr; info = info->next) {
    if (info->path == nullptr) continue;
    const std::string serial = wide_to_utf8(info->serial_number);
    if (target.serial && serial != *target.serial) {
      other_serials.push_back(serial);
      continue;
    }
    Candidate& c = by_path[info->path];
    c.path = info->path;
    c.serial = serial;
    c.vendor_page = c.vendor_page || info->usage_page == kHidUsagePage;
  }
  std::vector<Candidate> found;
  for (auto& [path, c] : by_path)
    if (c.vendor_page) found.push_back(c);
  if (found.empty())
    for (auto& [path, c] : by_path) found.push_back(c);

  const std::string id = format_usb_id(target.id);
  if (found.size() > 1) {
    std::string listing;
    for (const auto& c : found) {
      if (!listing.empty()) listing += ", ";
      listing += c.path + " (serial " + c.serial + ")";
    }
    throw std::invalid_argument(name + ": " + std::to_string(found.size()) + " HID interfaces " + id + " match: " + listing +
                                "; add the serial, e.g. hid:" + id + ":" + found.front().serial);
  }
  if (found.empty()) {
    if (target.serial && !other_serials.empty()) {
      std::string serials;
      for (const auto& s : other_serials) {
        if (!serials.empty()) serials += ", ";
        serials += s;
      }
      throw TransportError(TransportError::Kind::not_found,
                           name + ": no HID device " + id + " has serial '" + *target.serial + "' (attached: " + serials + ")");
    }
    throw TransportError(TransportError::Kind::not_found, name + ": no HID device " + id + " is attached");
  }
  return found.front();
}

}  // namespace

HidTransport::HidTransport(const HidTarget& target) {
  ensure_hidapi_started();
  const std::string name = format_target(target);
  const Candidate chosen = choose(target, name);
  path_ = chosen.path;
  description_ = format_target(HidTarget{target.id, chosen.serial.empty() ? target.serial : chosen.serial});
  device_ = hid_open_path(path_.c_str());
  if (device_ == nullptr) {
    const std::string message = wide_to_utf8(hid_error(nullptr));
    const int error_number = probe_open_errno(path_);
    throw hid_failure(HidOperation::open, error_number, message, node_exists(path_), description_, path_);
  }
}

HidTransport::~HidTransport() { hid_close(device_); }

std::string HidTransport::describe() const { return description_; }

void HidTransport::fail(HidOperation operation, int error_number) const {
  throw hid_failure(operation, error_number, wide_to_utf8(hid_error(device_)), node_exists(path_), description_, path_);
}

void HidTransport::write(std::span<const std::uint8_t> bytes) {
  for (const HidReport& report : split_into_reports(bytes)) {
    // hidapi's convention: byte 0 is the report ID, 0 for a device without numbered reports;
    // the kernel strips it, so the device receives exactly the 64-byte report.
    std::array<std::uint8_t, 1 + protocol::kHidReportBytes> buffer{};
    std::copy(report.begin(), report.end(), buffer.begin() + 1);
    errno = 0;
    const int n = hid_write(device_, buffer.data(), buffer.size());
    if (n < 0) fail(HidOperation::write, errno);
    // Kernels count the report-ID byte or not depending on the path the report takes; fewer than
    // the report itself is a short write either way.
    if (static_cast<std::size_t>(n) < protocol::kHidReportBytes)
      throw TransportError(TransportError::Kind::io, description_ + ": short HID write (" + std::to_string(n) + " bytes)");
  }
}

std::size_t HidTransport::read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) {
  if (out.empty()) return 0;
  if (!pending_.empty()) return pending_.take(out);
  const Deadline deadline(timeout);
  std::size_t filled = 0;
  for (;;) {
    // Wait only for the first report; after that take what is already queued, without waiting.
    const int wait_ms = filled == 0 ? deadline.remaining_ms() : 0;
    HidReport report{};
    errno = 0;
    const int n = hid_read_timeout(device_, report.data(), report.size(), wait_ms);
    if (n < 0) {
      if (filled > 0) return filled;  // deliver what came; the failure shows again next call
      fail(HidOperation::read, errno);
    }
    if (n == 0) {
      if (filled > 0 || deadline.expired()) return filled;
      continue;
    }
    const protocol::HidReportView view = protocol::decode_hid_report(report.data(), static_cast<std::size_t>(n));
    if (view.status == protocol::HidReportStatus::payload) {
      filled += pending_.deliver({view.payload, view.length}, out.subspan(filled));
      if (!pending_.empty() || filled == out.size()) return filled;
      continue;
    }
    if (view.status == protocol::HidReportStatus::empty) ++empty_reports_;
    else ++malformed_reports_;
    if (filled == 0 && deadline.expired()) return 0;
  }
}

}  // namespace radbake
