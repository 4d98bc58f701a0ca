// The flash's unique id (W25Q080 and most 25-series parts: command 4Bh, four dummy bytes, then
// 8 bytes of id), the id pico-sdk's pico_unique_id uses too. The RP2040 has no per-chip id of its
// own, so this is what makes each Pico's USB serial number its own.
//
// The command needs the SSI out of execute-in-place mode, so no instruction may come from flash
// while it runs: the function lives in RAM (section .ramfunc, which memory.ld places in RAM with
// its bytes in flash, copied here before the call), calls nothing, and touches registers through
// pointers it holds itself. No interrupt is enabled, and
// nothing else reads flash meanwhile. Afterwards the SSI gets back exactly the XIP setup boot2
// gave it; the flash's contents are unchanged, so the XIP cache stays valid.
#include "pico_board.h"
#include "rp2040.h"

extern "C" uint32_t __ramfunc_start, __ramfunc_end, __ramfunc_load;

namespace radbake::board {
namespace {

using namespace rp2040;

constexpr uint8_t kReadUniqueId = 0x4B;
constexpr uint32_t kDummyBytes = 4;
constexpr uint32_t kSpinLimit = 100000;

__attribute__((section(".ramfunc.radbake_flash_unique_id"), noinline)) void read_id_from_ram(uint8_t* id) {
  volatile uint32_t* const ssi = reinterpret_cast<volatile uint32_t*>(kXipSsi);
  volatile uint32_t* const chip_select = reinterpret_cast<volatile uint32_t*>(kQspiSsCtrl);
  const uint32_t select_normal = *chip_select & ~(3u << kOutOverShift);

  ssi[kSsiSsienr / 4] = 0;
  const uint32_t xip_ctrlr0 = ssi[kSsiCtrlr0 / 4];
  ssi[kSsiCtrlr0 / 4] = kSsiCtrlr0Dfs8;
  ssi[kSsiSer / 4] = 1;
  ssi[kSsiSsienr / 4] = 1;
  // Chip select held low by hand for the whole command: the SSI would raise it whenever its
  // transmit FIFO runs dry between bytes.
  *chip_select = select_normal | (kOutOverLow << kOutOverShift);
  constexpr uint32_t kBytes = 1 + kDummyBytes + kUniqueIdBytes;
  for (uint32_t k = 0; k < kBytes; ++k) {
    ssi[kSsiDr0 / 4] = k == 0 ? kReadUniqueId : 0;
    for (uint32_t spin = 0; spin < kSpinLimit && ssi[kSsiRxflr / 4] == 0; ++spin) {
    }
    const uint32_t byte = ssi[kSsiDr0 / 4];
    if (k > kDummyBytes) id[k - 1 - kDummyBytes] = static_cast<uint8_t>(byte);
  }
  *chip_select = select_normal | (kOutOverHigh << kOutOverShift);

  ssi[kSsiSsienr / 4] = 0;
  ssi[kSsiCtrlr0 / 4] = xip_ctrlr0;
  ssi[kSsiSsienr / 4] = 1;
  *chip_select = select_normal;
}

}  // namespace

void read_flash_unique_id(uint8_t (&id)[kUniqueIdBytes]) {
  // Word copies through volatile pointers, as startup copies .data: no library call from here.
  const volatile uint32_t* from = &__ramfunc_load;
  for (volatile uint32_t* to = &__ramfunc_start; to < &__ramfunc_end;) *to++ = *from++;
  asm volatile("dsb\n isb" ::: "memory");  // the copied code is what the core fetches next
  read_id_from_ram(id);
}

}  // namespace radbake::board
