// The link: the nRF51 UART at 115200 8N1 on the micro:bit's interface-chip pins, polled through
// its RXDRDY and TXDRDY events. It cannot sleep on its UART here: the receive interrupt did not
// wake WFI under QEMU 7.2's nRF51 model, so link_wait returns at once.
#include "board_link.h"
#include "nrf51.h"

namespace radbake::board {

void clock_init();

namespace {
bool g_transmitted = false;  // a byte was sent whose TXDRDY has not been seen yet
}

void init() {
  using namespace nrf51;
  clock_init();
  reg(kUart0 + kPselTxd) = kMicrobitTxPin;
  reg(kUart0 + kPselRxd) = kMicrobitRxPin;
  reg(kUart0 + kBaudrate) = kBaud115200;
  reg(kUart0 + kEnable) = kEnableUart;
  reg(kUart0 + kTasksStartRx) = 1;
  reg(kUart0 + kTasksStartTx) = 1;
}

bool link_read(uint8_t* byte) {
  using namespace nrf51;
  if (reg(kUart0 + kEventsRxdRdy) == 0) return false;
  reg(kUart0 + kEventsRxdRdy) = 0;  // cleared before RXD is read, so a next byte sets it again
  *byte = static_cast<uint8_t>(reg(kUart0 + kRxd));
  return true;
}

void link_write(const uint8_t* bytes, size_t length) {
  using namespace nrf51;
  for (size_t k = 0; k < length; ++k) {
    if (g_transmitted) {
      while (reg(kUart0 + kEventsTxdRdy) == 0) {
      }
    }
    reg(kUart0 + kEventsTxdRdy) = 0;
    reg(kUart0 + kTxd) = bytes[k];
    g_transmitted = true;
  }
}

void link_wait() {}

}  // namespace radbake::board
