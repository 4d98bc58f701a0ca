// The reset interface's board hook (firmware/usb/reset_interface.h) on the RP2040: into BOOTSEL
// through the boot ROM's reset_usb_boot, plainly through the watchdog, as pico-sdk does both.
#include <stdint.h>

#include "rp2040.h"
#include "usb/reset_interface.h"

namespace {

using radbake::board::rp2040::reg;

// The boot ROM's function table (RP2040 datasheet 2.8.3): 16-bit pointers at 0x14 (the table) and
// 0x18 (the lookup function), a function found by its two-character code.
using RomTableLookup = void* (*)(const uint16_t* table, uint32_t code);
using ResetUsbBoot = void (*)(uint32_t gpio_activity_pin_mask, uint32_t disable_interface_mask);
constexpr uint32_t rom_code(char a, char b) { return static_cast<uint32_t>(a) | static_cast<uint32_t>(b) << 8; }

void* rom_function(uint32_t code) {
  // The ROM's first page is at address 0: the address goes through an empty asm, so GCC does not
  // take the read for a null pointer's (-Warray-bounds), as pico-sdk's rom_hword_as_ptr avoids too.
  const auto half = [](uint32_t address) {
    __asm__("" : "+r"(address));
    return static_cast<uintptr_t>(*reinterpret_cast<const volatile uint16_t*>(address));
  };
  const auto lookup = reinterpret_cast<RomTableLookup>(half(0x18));
  return lookup(reinterpret_cast<const uint16_t*>(half(0x14)), code);
}

// Watchdog (4.7) and power-on state machine (2.13): the watchdog's trigger resets every block
// WDSEL names; the oscillators are left running, as pico-sdk's watchdog_reboot leaves them.
// SCRATCH4 cleared: the boot ROM boots from flash rather than to a vector a previous run left.
constexpr uint32_t kWatchdog = 0x40058000u, kWatchdogCtrl = 0x00, kWatchdogScratch4 = 0x1C, kWatchdogTrigger = 1u << 31;
constexpr uint32_t kPsmWdsel = 0x40010000u + 0x08, kPsmAll = 0x1FFFF, kPsmOscillators = 0x3;

}  // namespace

void radbake::fw::board_reboot(bool to_bootsel, uint8_t disable_mask) {
  __asm__ volatile("cpsid i" ::: "memory");
  if (to_bootsel) {
    // Neither returns. No activity LED: the Pico's LED pin is the firmware's, not the ROM's.
    const auto reset_usb_boot = reinterpret_cast<ResetUsbBoot>(rom_function(rom_code('U', 'B')));
    reset_usb_boot(0, disable_mask);
  }
  reg(kPsmWdsel) = kPsmAll & ~kPsmOscillators;
  reg(kWatchdog + kWatchdogScratch4) = 0;
  reg(kWatchdog + kWatchdogCtrl) = kWatchdogTrigger;
  for (;;) __asm__ volatile("wfi");
}
