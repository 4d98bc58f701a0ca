// A stand-in for the one part of the boot ROM the image calls while it runs: the function table
// (RP2040 datasheet 2.8.3) and reset_usb_boot, which the reset interface's BOOTSEL request ends
// in (boards/rp2040-pico/reboot.cpp). The npm package ships no boot ROM (boot.mjs), so without
// this the image would read a zero table pointer and jump to address 0.
//
// The ROM's first bytes are laid out as the real ROM's are: a 16-bit pointer to the function table
// at 0x14 and one to rom_table_lookup at 0x18. The table maps the two-character code 'UB' to
// reset_usb_boot. Both functions are a BKPT the harness answers in JavaScript: the lookup walks
// the table the image passed (so the image's own lookup call is what is tested, not a shortcut),
// and reset_usb_boot reports its two arguments and whether interrupts were masked, as the image
// masks them before the call. What the real ROM then does (reset the chip into its USB boot
// device, 2e8a:0003) is not modelled: the harness stops there.
const kTablePointer = 0x14, kLookupPointer = 0x18;
const kTable = 0x100, kLookup = 0x200, kResetUsbBoot = 0x210;
const kBreakLookup = 0xb0, kBreakResetUsbBoot = 0xb1;
const kBkpt = 0xbe00;

export const romCode = (a, b) => a.charCodeAt(0) | (b.charCodeAt(0) << 8);
const codeText = (code) => String.fromCharCode(code & 0xff, (code >> 8) & 0xff);

// onResetUsbBoot({ gpioActivityPinMask, disableInterfaceMask, interruptsMasked }) is called when
// the image calls reset_usb_boot; onUnknown(text) when it looks up a code the table does not have.
export function installRomFunctions(rp2040, { onResetUsbBoot, onUnknown }) {
  const rom = new DataView(rp2040.bootrom.buffer, rp2040.bootrom.byteOffset, rp2040.bootrom.byteLength);
  rom.setUint16(kTablePointer, kTable, true);
  rom.setUint16(kLookupPointer, kLookup | 1, true); // a Thumb function pointer
  rom.setUint16(kTable, romCode('U', 'B'), true);
  rom.setUint16(kTable + 2, kResetUsbBoot | 1, true);
  rom.setUint32(kTable + 4, 0, true); // the table ends at a zero code
  rom.setUint16(kLookup, kBkpt | kBreakLookup, true);
  rom.setUint16(kResetUsbBoot, kBkpt | kBreakResetUsbBoot, true);

  const core = rp2040.core;
  const returnToCaller = () => {
    core.PC = core.LR & ~1; // rp2040js keeps PC without the Thumb bit (bx lr)
  };
  const previous = rp2040.onBreak;
  rp2040.onBreak = (code) => {
    const at = (core.PC - 2) & ~1;
    if (code === kBreakLookup && at === kLookup) {
      // rom_table_lookup(const uint16_t* table, uint32_t code): the function for code, or 0.
      let found = 0;
      for (let entry = core.registers[0] >>> 0, k = 0; k < 64; ++k, entry += 4) {
        const entryCode = rp2040.readUint16(entry);
        if (entryCode === 0) break;
        if (entryCode === (core.registers[1] & 0xffff)) {
          found = rp2040.readUint16(entry + 2);
          break;
        }
      }
      if (!found) onUnknown(codeText(core.registers[1]));
      core.registers[0] = found;
      returnToCaller();
    } else if (code === kBreakResetUsbBoot && at === kResetUsbBoot) {
      onResetUsbBoot({
        gpioActivityPinMask: core.registers[0] >>> 0,
        disableInterfaceMask: core.registers[1] >>> 0,
        interruptsMasked: core.PM,
      });
    } else previous(code);
  };
}
