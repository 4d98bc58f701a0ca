// The link: UART0 (PL011) at 115200 8N1 with its FIFOs, polled. Its receive interrupt is enabled
// in the UART and the NVIC but masked by PRIMASK: never taken, it still wakes the core from WFI,
// so the board sleeps until a byte arrives instead of polling QEMU's device model flat out.
#include "board_link.h"
#include "lm3s6965.h"

namespace radbake::board {

void clock_init();

void init() {
  using namespace lm3s6965;
  asm volatile("cpsid i" ::: "memory");
  clock_init();
  reg(kGpioA + kGpioAfsel) |= 0x3u;  // PA0 U0RX, PA1 U0TX
  reg(kGpioA + kGpioDen) |= 0x3u;
  reg(kUart0 + kUartCr) = 0;
  // 50 MHz / (16 · 115200) = 27.127: integer 27, fraction round(0.127 · 64) = 8.
  reg(kUart0 + kUartIbrd) = 27;
  reg(kUart0 + kUartFbrd) = 8;
  reg(kUart0 + kUartLcrh) = kLcrh8Bits | kLcrhFifos;
  reg(kUart0 + kUartImsc) = kImscRx;
  reg(kNvicIser0) = 1u << kUart0Irq;
  reg(kUart0 + kUartCr) = kCrEnable | kCrTx | kCrRx;
}

bool link_read(uint8_t* byte) {
  using namespace lm3s6965;
  if ((reg(kUart0 + kUartFr) & kFrRxEmpty) != 0) return false;
  *byte = static_cast<uint8_t>(reg(kUart0 + kUartDr));
  return true;
}

void link_write(const uint8_t* bytes, size_t length) {
  using namespace lm3s6965;
  for (size_t k = 0; k < length; ++k) {
    while ((reg(kUart0 + kUartFr) & kFrTxFull) != 0) {
    }
    reg(kUart0 + kUartDr) = bytes[k];
  }
}

void link_wait() {
  using namespace lm3s6965;
  // Clear a wake-up left from bytes already read, look once more, then sleep: a byte that lands
  // in between sets the pending bit again and WFI returns at once.
  reg(kNvicIcpr0) = 1u << kUart0Irq;
  if ((reg(kUart0 + kUartFr) & kFrRxEmpty) == 0) return;
  asm volatile("wfi" ::: "memory");
}

}  // namespace radbake::board
