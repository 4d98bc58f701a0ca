// `radbake devices`: what is attached that could be a target, and what each one says about itself.
// Lists by USB descriptors first (nothing is written to a device that is not ours), then opens
// each openable one and asks HELLO for its firmware and capacity. Says plainly when nothing is
// found, and why a found one cannot be opened.
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.h"
#include "flash/flash_error.h"
#include "flash/usb_boards.h"
#include "target/target_link.h"
#include "transport/device_list.h"
#include "transport/open_transport.h"
#include "transport/target_spec.h"
#include "transport/usb_ids.h"

namespace radbake::cli {
namespace {

struct DevicesOptions {
  bool json = false;
  int timeout_ms = 300;
};

struct Probe {
  bool answered = false;
  protocol::HelloReply hello{};
  std::string problem;
};

Probe probe(const DeviceCandidate& device, int timeout_ms) {
  Probe p;
  if (!device.openable) {
    p.problem = device.problem;
    return p;
  }
  try {
    auto transport = open_device_transport(parse_target(device.target));
    TargetLink link(*transport, {std::chrono::milliseconds(timeout_ms), 2});
    p.hello = link.handshake();
    p.answered = true;
  } catch (const std::exception& e) {
    p.problem = e.what();
  }
  return p;
}

std::string version_of(const protocol::HelloReply& h) {
  char text[64];
  std::snprintf(text, sizeof text, "%u.%u.%u (build %08x)", h.firmware_major, h.firmware_minor, h.firmware_patch, h.build_id);
  return text;
}

// Boards in BOOTSEL (the RP2040 boot ROM, 2e8a:0003): nothing to handshake with, but what
// `radbake flash` writes to. A libusb that cannot start is a warning, as for the targets.
std::vector<flash::UsbBoard> bootsel_boards(std::vector<std::string>& warnings) {
  try {
    return flash::list_bootsel_boards();
  } catch (const flash::FlashError& e) {
    warnings.push_back(std::string("bootsel: ") + e.what());
    return {};
  }
}

int run_devices(const DevicesOptions& o) {
  DeviceListing listing = list_devices();
  const std::vector<flash::UsbBoard> bootsel = bootsel_boards(listing.warnings);
  nlohmann::json out = nlohmann::json::array();
  if (!o.json) {
    for (const auto& w : listing.warnings) std::fprintf(stderr, "radbake devices: warning: %s\n", w.c_str());
    if (listing.devices.empty() && bootsel.empty())
      std::printf(
          "no radbake target found (looked for USB %s over usb, hid and serial); the emulator is always "
          "available as --target emulator\n",
          format_usb_id(radbake_usb_id).c_str());
  }
  for (const DeviceCandidate& d : listing.devices) {
    const Probe p = probe(d, o.timeout_ms);
    if (o.json) {
      nlohmann::json j{{"transport", transport_name(d.transport)},
                       {"target", d.target},
                       {"path", d.path},
                       {"serial", d.serial},
                       {"product", d.product},
                       {"answered", p.answered}};
      if (p.answered)
        j["firmware"] = {{"name", p.hello.target_name},
                         {"version", version_of(p.hello)},
                         {"arena_bytes", p.hello.arena_bytes},
                         {"max_payload", p.hello.max_payload}};
      else j["problem"] = p.problem;
      out.push_back(j);
      continue;
    }
    std::printf("%-7s %-32s %s %s\n", std::string(transport_name(d.transport)).c_str(), d.target.c_str(), d.product.c_str(),
                d.serial.empty() ? "" : ("serial " + d.serial).c_str());
    if (p.answered)
      std::printf("        firmware '%s' %s, %u bytes for scenes, %u-byte frames\n", p.hello.target_name,
                  version_of(p.hello).c_str(), p.hello.arena_bytes, p.hello.max_payload);
    else std::printf("        cannot be used: %s\n", p.problem.c_str());
  }
  nlohmann::json in_bootsel = nlohmann::json::array();
  for (const flash::UsbBoard& b : bootsel) {
    if (o.json) {
      in_bootsel.push_back({{"usb_id", format_usb_id(flash::kBootromUsbId)},
                            {"path", b.path},
                            {"serial", b.serial},
                            {"openable", b.openable},
                            {"problem", b.problem}});
      continue;
    }
    std::printf("bootsel %-32s RP2040 boot ROM %s\n", b.path.c_str(), b.serial.empty() ? "" : ("serial " + b.serial).c_str());
    if (b.openable)
      std::printf("        in BOOTSEL: radbake flash%s writes the Pico image to it\n",
                  b.serial.empty() ? "" : (" --serial " + b.serial).c_str());
    else std::printf("        cannot be used: %s\n", b.problem.c_str());
  }
  if (o.json)
    std::printf("%s\n",
                nlohmann::json{{"devices", out}, {"bootsel", in_bootsel}, {"warnings", listing.warnings}}.dump(2).c_str());
  return 0;
}

}  // namespace

void add_devices_command(CLI::App& app) {
  auto options = std::make_shared<DevicesOptions>();
  CLI::App* devices = app.add_subcommand("devices", "List attached targets with their firmware and capacity");
  devices->add_flag("--json", options->json, "Print JSON instead of text");
  devices->add_option("--timeout", options->timeout_ms, "Milliseconds to wait for each device's HELLO")
      ->check(CLI::Range(10, 10000));
  devices->callback([options] { run_devices(*options); });
}

}  // namespace radbake::cli
