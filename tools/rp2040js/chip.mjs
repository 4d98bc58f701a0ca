// Where rp2040js 1.4.3 falls short of the RP2040 the image needs, patched into one RP2040 instance
// at run time (the package itself is left as installed):
//
// - WFI with PRIMASK set. ARMv6-M (ARM DDI 0419, B1.5.19): a pending interrupt that PRIMASK masks
//   still ends a WFI, and is not taken. rp2040js's checkForInterrupts takes it (it enters the
//   handler as if PRIMASK were clear). The image sleeps exactly so, with interrupts masked
//   (dcd_rp2040.cpp, dcd_wait), so the patched method wakes the core and leaves the interrupt pending.
// - The flash's unique id. rp2040js's SSI never fills its receive FIFO (RXFLR stays 0, DR0 reads
//   0), and IO_QSPI, whose SS override frames a command by hand, is not modelled. A stand-in for
//   IO_QSPI's chip-select register and a receive FIFO on the SSI give the image a flash chip that
//   answers command 4Bh (four dummy bytes, then the 8-byte id) with the id the harness is given.
// - ROSC. Not modelled: its RANDOMBIT reads 0xFFFFFFFF, so every boot would draw the same session
//   id. A stand-in gives a bit from the host's random source.
import { randomBytes } from 'node:crypto';

const kLowestPriority = 4; // rp2040js's "no exception active" priority (thread mode)

export function patchWfiWithPrimask(core) {
  const original = core.checkForInterrupts;
  core.checkForInterrupts = function checkForInterruptsArmv6m() {
    if (!this.waiting || !this.PM || this.pendingNMI) return original.call(this);
    // Sleeping with PRIMASK set: wake for an enabled, pending interrupt that would preempt what
    // runs now were PRIMASK clear; take nothing. The caller clears `waiting`; interruptsUpdated
    // stays set, so the next instruction checks again with PRIMASK in force (and takes nothing).
    const running = this.IPSR === 0 ? kLowestPriority : this.exceptionPriority(this.IPSR);
    const pending = this.pendingInterrupts & this.enabledInterrupts;
    for (let priority = 0; priority < running; ++priority) {
      if (pending & this.interruptPriorities[priority]) return true;
      if (this.pendingSVCall && priority === this.svCallPriority) return true;
      if (this.pendingPendSV && priority === this.pendSVPriority) return true;
      if (this.pendingSystick && priority === this.systickPriority) return true;
    }
    this.interruptsUpdated = false;
    return false;
  };
}

// A 25-series flash chip behind the SSI, for commands framed by the chip-select override: it
// answers 4Bh (read unique id) and returns 0xFF for the bytes of any other command.
class FlashChip {
  constructor(uniqueId) {
    this.uniqueId = uniqueId;
    this.selected = false;
    this.command = [];
  }
  select(low) {
    this.selected = low;
    this.command = [];
  }
  // The byte clocked in while `byte` is clocked out.
  exchange(byte) {
    const index = this.command.length;
    this.command.push(byte);
    if (this.command[0] === 0x4b && index >= 5 && index < 5 + this.uniqueId.length) return this.uniqueId[index - 5];
    return 0xff;
  }
}

const kSsiSsienr = 0x08, kSsiRxflr = 0x24, kSsiDr0 = 0x60, kSsiSr = 0x28;
const kSsiSrTfnf = 1 << 1, kSsiSrTfe = 1 << 2, kSsiSrRfne = 1 << 3;
const kSsCtrl = 0x0c, kOutOverShift = 8, kOutOverLow = 2;

export function supplyFlashUniqueId(rp2040, uniqueId) {
  const flash = new FlashChip(uniqueId);
  const ssi = rp2040.peripherals[0x18000];
  const rx = [];
  const read = ssi.readUint32.bind(ssi);
  const write = ssi.writeUint32.bind(ssi);
  ssi.readUint32 = (offset) => {
    if (offset === kSsiRxflr) return rx.length;
    if (offset === kSsiDr0 && rx.length > 0) return rx.shift();
    if (offset === kSsiSr) return kSsiSrTfnf | kSsiSrTfe | (rx.length > 0 ? kSsiSrRfne : 0);
    return read(offset);
  };
  ssi.writeUint32 = (offset, value) => {
    if (offset === kSsiDr0 && flash.selected && ssi.ssienr) rx.push(flash.exchange(value & 0xff));
    if (offset === kSsiSsienr && !value) rx.length = 0; // disabling the SSI empties its FIFOs
    write(offset, value);
  };
  // IO_QSPI: registers kept as written (reset value 0), the chip select's output override followed.
  const ioQspi = rp2040.peripherals[0x40018];
  const registers = new Map();
  ioQspi.readUint32 = (offset) => registers.get(offset) ?? 0;
  ioQspi.writeUint32 = (offset, value) => {
    registers.set(offset, value >>> 0);
    if (offset === kSsCtrl) flash.select(((value >>> kOutOverShift) & 3) === kOutOverLow);
  };
}

const kRoscRandomBit = 0x1c;

export function supplyRoscRandomBit(rp2040) {
  const rosc = rp2040.peripherals[0x40060];
  const registers = new Map();
  let pool = randomBytes(64), used = 0;
  rosc.readUint32 = (offset) => {
    if (offset !== kRoscRandomBit) return registers.get(offset) ?? 0;
    if (used === pool.length * 8) (pool = randomBytes(64)), (used = 0);
    const bit = (pool[used >> 3] >> (used & 7)) & 1;
    ++used;
    return bit;
  };
  rosc.writeUint32 = (offset, value) => registers.set(offset, value >>> 0);
}
