// The reset interface's board hook (firmware/usb/reset_interface.h) on the emulator: it has no
// boot ROM to reboot into and no flash to boot from, so it says what was asked on stderr and
// carries on as it was (the request has been acknowledged; the session and the link are kept).
// The host then waits in vain for 2e8a:0003 and its `radbake flash` times out, naming the wait.
#include <stdio.h>

#include "usb/reset_interface.h"

void radbake::fw::board_reboot(bool to_bootsel, uint8_t disable_mask) {
  if (to_bootsel)
    fprintf(stderr,
            "radbake-emulator: reset interface: reboot into BOOTSEL asked (interfaces mask 0x%02x); an emulator has no boot "
            "ROM, carrying on\n",
            disable_mask);
  else fprintf(stderr, "radbake-emulator: reset interface: reboot asked; an emulator has no flash to boot, carrying on\n");
}
