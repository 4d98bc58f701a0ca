// The hidapi part of the device listing.
#include <hidapi.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <memory>

#include "radbake/usb_identity.h"
#include "transport/device_list.h"
#include "transport/hid_errors.h"
#include "transport/hid_library.h"
#include "transport/target_spec.h"
#include "transport/wide_string.h"

namespace radbake {
namespace {

struct EnumerationDeleter {
  void operator()(hid_device_info* list) const { hid_free_enumeration(list); }
};

}  // namespace

void list_hid_devices(const DeviceListOptions& options, DeviceListing& listing) {
  ensure_hidapi_started();
  const std::unique_ptr<hid_device_info, EnumerationDeleter> list(hid_enumerate(0, 0));
  // hidapi lists one entry per top-level collection: keep one per hidraw node.
  std::map<std::string, DeviceCandidate> by_path;
  for (const hid_device_info* info = list.get(); info != nullptr; info = info->next) {
    if (info->path == nullptr) continue;
    const UsbId id{info->vendor_id, info->product_id};
    const bool ours = std::find(options.ids.begin(), options.ids.end(), id) != options.ids.end();
    const bool vendor_page = info->usage_page == kHidUsagePage;
    if (!ours && !(options.any_vendor_page_hid && vendor_page)) continue;
    if (by_path.count(info->path) != 0) continue;

    DeviceCandidate candidate;
    candidate.transport = DeviceTransport::hid;
    candidate.vid = id.vid;
    candidate.pid = id.pid;
    candidate.serial = wide_to_utf8(info->serial_number);
    candidate.manufacturer = wide_to_utf8(info->manufacturer_string);
    candidate.product = wide_to_utf8(info->product_string);
    candidate.path = info->path;
    candidate.target = format_target(
        HidTarget{id, candidate.serial.empty() ? std::nullopt : std::optional<std::string>(candidate.serial)});
    // Opening a hidraw node sends nothing to the device; it only asks the kernel for access.
    const int error_number = probe_open_errno(candidate.path);
    candidate.openable = error_number == 0;
    if (error_number == EACCES || error_number == EPERM) candidate.problem = std::string(hid_permission_hint);
    else if (error_number != 0) candidate.problem = std::string("cannot open: ") + std::strerror(error_number);
    by_path.emplace(candidate.path, std::move(candidate));
  }
  for (auto& [path, candidate] : by_path) listing.devices.push_back(std::move(candidate));
}

}  // namespace radbake
