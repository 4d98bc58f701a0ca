// `radbake flash [IMAGE]`: the Pico image onto a board, the way picotool loads one, over libusb
// and without mounting anything. A running radbake board is asked to reboot into the boot ROM
// (the firmware's reset interface); the boot ROM's device (2e8a:0003) then takes the image through
// its PICOBOOT interface (host/flash: exclusive access, exit XIP, erase, write, read back and
// compare, reboot); the board must come back as radbake firmware with the image's build id.
// Every failure is a named error and exit 1, and one after the first erase says the flash is
// partly written.
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "commands.h"
#include "flash/flash_error.h"
#include "flash/flash_image.h"
#include "flash/picoboot_usb.h"
#include "flash/uf2_image.h"
#include "flash/usb_boards.h"
#include "io/interruption.h"
#include "progress.h"
#include "target/target_link.h"
#include "transport/open_transport.h"
#include "transport/target_spec.h"

namespace radbake::cli {
namespace {

using flash::FlashError;

struct FlashOptions {
  std::string image = RADBAKE_DEFAULT_PICO_UF2;
  std::string board = "rp2040-pico";
  std::optional<std::string> serial;
  bool quiet = false;
  int timeout_s = 10;
};

// Polls `find` until it gives a board or the time is up (USB enumeration takes a second or two).
template <class Find>
std::optional<flash::UsbBoard> wait_for(Find find, int timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  for (;;) {  // bounded by the deadline
    if (auto board = find()) return board;
    if (std::chrono::steady_clock::now() >= end || stop_signal() != 0) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

std::optional<flash::UsbBoard> with_serial(const std::vector<flash::UsbBoard>& boards, const std::string& serial) {
  for (const auto& b : boards)
    if (b.serial == serial && b.openable) return b;
  return std::nullopt;
}

// The one board to flash, in BOOTSEL: chosen among boards already there and running radbake
// boards, which are asked to reboot into it first.
std::string board_in_bootsel(const FlashOptions& o) {
  const auto bootsel = flash::list_bootsel_boards();
  const auto running = flash::list_resettable_boards();
  std::vector<flash::UsbBoard> all = bootsel;
  all.insert(all.end(), running.begin(), running.end());
  const flash::UsbBoard chosen = flash::choose_board(all, o.serial, "RP2040 board (radbake firmware or BOOTSEL)");
  if (with_serial(bootsel, chosen.serial)) return chosen.serial;
  if (chosen.serial.empty())
    throw FlashError(FlashError::Kind::no_device, "the radbake board at " + chosen.path + " has no serial number to find it by");
  if (!o.quiet) std::fprintf(stderr, "radbake flash: asking board %s to reboot into BOOTSEL\n", chosen.serial.c_str());
  flash::request_bootsel(chosen.serial);
  if (!wait_for([&] { return with_serial(flash::list_bootsel_boards(), chosen.serial); }, o.timeout_s))
    throw FlashError(FlashError::Kind::timeout,
                     "board " + chosen.serial + " did not enumerate as the boot ROM (2e8a:0003) within " +
                         std::to_string(o.timeout_s) + " s of the reboot request; its flash is untouched");
  return chosen.serial;
}

void run_flash(const FlashOptions& o) {
  if (o.board != "rp2040-pico")
    throw std::invalid_argument("flash: --board " + o.board + ": only rp2040-pico is flashed (the QEMU boards load their ELF)");
  const flash::FlashImage image = flash::read_uf2(o.image);
  const std::string serial = board_in_bootsel(o);

  const auto link = flash::open_picoboot(serial);
  flash::PicobootClient client(*link);
  std::unique_ptr<Progress> bar;
  std::string phase;
  flash::flash_image(client, image.address, image.bytes, [&](std::string_view now, std::size_t done, std::size_t total) {
    if (phase != now) {
      if (bar) bar->done();
      phase = std::string(now);
      bar = std::make_unique<Progress>(phase, o.quiet);
    }
    bar->update(static_cast<double>(done) / static_cast<double>(total));
  });
  if (bar) bar->done();

  // The board reboots into the image: it must come back as radbake firmware with its build id.
  if (!wait_for([&] { return with_serial(flash::list_resettable_boards(), serial); }, o.timeout_s))
    throw FlashError(FlashError::Kind::timeout,
                     "board " + serial + " was flashed and verified but did not enumerate as radbake firmware within " +
                         std::to_string(o.timeout_s) + " s of its reboot");
  auto transport = open_device_transport(parse_target("usb:" + format_usb_id(radbake_usb_id) + ":" + serial));
  TargetLink target(*transport, {std::chrono::milliseconds(1000), 3});
  const protocol::HelloReply& hello = target.handshake();
  char built[64];
  std::snprintf(built, sizeof built, "%u.%u.%u (build %08x)", hello.firmware_major, hello.firmware_minor, hello.firmware_patch,
                hello.build_id);
  if (image.build_id && hello.build_id != *image.build_id) {
    char detail[96];
    std::snprintf(detail, sizeof detail, "the image's build id is %08x, the board runs build %08x", *image.build_id,
                  hello.build_id);
    throw FlashError(FlashError::Kind::wrong_build, "board " + serial + " was flashed and verified, but " + detail);
  }
  std::printf("flashed %s (%zu bytes) to board %s: it runs radbake %s%s\n", o.image.c_str(), image.bytes.size(), serial.c_str(),
              built, image.build_id ? ", the image's build" : " (the image carries no build id to compare)");
}

}  // namespace

void add_flash_command(CLI::App& app) {
  auto o = std::make_shared<FlashOptions>();
  CLI::App* cmd = app.add_subcommand("flash", "Write the Pico image to a board over USB (no drive to mount), and check it runs");
  cmd->add_option("image", o->image, "The UF2 to flash (default: this build's Pico image)");
  cmd->add_option("--board", o->board, "The board the image is for")->check(CLI::IsMember({"rp2040-pico"}));
  cmd->add_option("--serial", o->serial, "The board's serial number (radbake devices lists it), when several are attached");
  cmd->add_flag("--quiet", o->quiet, "No progress on stderr");
  cmd->add_option("--timeout", o->timeout_s, "Seconds to wait for the board to re-enumerate after each reboot")
      ->check(CLI::Range(1, 120));
  cmd->callback([o] {
    try {
      run_flash(*o);
    } catch (const FlashError& e) {
      throw std::runtime_error("flash: " + std::string(flash::flash_error_name(e.kind())) + ": " + e.what());
    }
  });
}

}  // namespace radbake::cli
