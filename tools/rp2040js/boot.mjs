// What the RP2040's boot ROM does on a flash boot (datasheet 2.8.1), done here because the npm
// package ships no boot ROM: read the first 256 bytes of flash, check boot stage 2's CRC-32 in its
// last 4 bytes (an image whose CRC fails would not boot: the ROM falls back to USB BOOTSEL, here
// it is an error), copy the 256 bytes to the top of SRAM (0x20041F00) and enter boot2 at its first
// byte in Thumb state with LR = 0 (boot2's sign that the ROM called it, so it enters the image
// through its vector table rather than returning).
//
// Not done, as the ROM does them and rp2040js has nothing to show for them: holding core 1 in its
// wait loop (rp2040js runs one core), the watchdog scratch-register boot paths, the flash's
// power-up and continuous-read exit sequences over the SSI (rp2040js reads flash straight from
// its array, whatever the SSI holds), and choosing BOOTSEL on a pulled-down QSPI chip select.
export const kBoot2Bytes = 256;
export const kBoot2Sram = 0x20041f00;
// The ROM's stack at that point: just below the copy, in SRAM bank 5.
export const kRomStackTop = kBoot2Sram;

// CRC-32 as the boot ROM computes it: polynomial 0x04C11DB7, MSB first, initial value 0xFFFFFFFF,
// no final XOR (the MPEG-2 variant), over the first 252 bytes.
export function boot2Crc(bytes) {
  let crc = 0xffffffff;
  for (const byte of bytes) {
    crc ^= byte << 24;
    for (let bit = 0; bit < 8; ++bit) crc = crc & 0x80000000 ? (crc << 1) ^ 0x04c11db7 : crc << 1;
  }
  return crc >>> 0;
}

export function bootFromFlash(rp2040) {
  const boot2 = rp2040.flash.subarray(0, kBoot2Bytes);
  const stored = new DataView(boot2.buffer, boot2.byteOffset, kBoot2Bytes).getUint32(kBoot2Bytes - 4, true);
  const computed = boot2Crc(boot2.subarray(0, kBoot2Bytes - 4));
  if (stored !== computed)
    throw new Error(
      `boot stage 2's CRC-32 is 0x${stored.toString(16)}, its 252 bytes give 0x${computed.toString(16)}: ` +
        'the boot ROM would not run it (it would enter BOOTSEL)',
    );
  rp2040.sram.set(boot2, kBoot2Sram - 0x20000000);
  const core = rp2040.core;
  core.SP = kRomStackTop;
  core.LR = 0;
  core.PC = kBoot2Sram; // rp2040js keeps PC without the Thumb bit; the core is always in Thumb state
}
