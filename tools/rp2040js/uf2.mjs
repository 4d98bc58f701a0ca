// Reads a UF2 file (the format the RP2040's boot ROM takes over USB mass storage) into the flash
// image it describes, checking each 512-byte block as the boot ROM does: both start magics and the
// end magic, the RP2040 family ID, a 256-byte payload at a 256-byte-aligned flash address, and a
// consistent block count. Anything else is an error naming the block, not a silently skipped one.
const kBlockBytes = 512;
const kMagicStart0 = 0x0a324655;
const kMagicStart1 = 0x9e5d5157;
const kMagicEnd = 0x0ab16f30;
const kFlagFamilyIdPresent = 0x00002000;
const kFlagNotMainFlash = 0x00000001;
export const kRp2040FamilyId = 0xe48bff56;
export const kFlashBase = 0x10000000;
const kFlashBytes = 2 * 1024 * 1024; // the Pico's W25Q080 (16 Mbit)

// Returns [{offset, bytes}] in block order: offsets from the start of flash.
export function readUf2(data, name = 'image') {
  if (data.length === 0 || data.length % kBlockBytes !== 0)
    throw new Error(`${name}: ${data.length} bytes is not a whole number of ${kBlockBytes}-byte UF2 blocks`);
  const view = new DataView(data.buffer, data.byteOffset, data.byteLength);
  const blocks = data.length / kBlockBytes;
  const pieces = [];
  for (let k = 0; k < blocks; ++k) {
    const at = k * kBlockBytes;
    const word = (i) => view.getUint32(at + 4 * i, true);
    const where = `${name}: block ${k}`;
    if (word(0) !== kMagicStart0 || word(1) !== kMagicStart1 || view.getUint32(at + kBlockBytes - 4, true) !== kMagicEnd)
      throw new Error(`${where}: bad UF2 magic`);
    const flags = word(2), address = word(3), size = word(4), number = word(5), total = word(6), family = word(7);
    if (flags & kFlagNotMainFlash) continue; // comments and the like: the ROM skips them too
    if (!(flags & kFlagFamilyIdPresent) || family !== kRp2040FamilyId)
      throw new Error(`${where}: family 0x${family.toString(16)} is not the RP2040's (0x${kRp2040FamilyId.toString(16)})`);
    if (size !== 256 || address % 256 !== 0)
      throw new Error(`${where}: payload of ${size} bytes at 0x${address.toString(16)}, not 256 bytes on a 256-byte boundary`);
    if (address < kFlashBase || address + size > kFlashBase + kFlashBytes)
      throw new Error(`${where}: address 0x${address.toString(16)} is outside the Pico's 2 MiB of flash`);
    if (number !== k || total !== blocks)
      throw new Error(`${where}: numbered ${number} of ${total}, expected ${k} of ${blocks}`);
    pieces.push({ offset: address - kFlashBase, bytes: data.subarray(at + 32, at + 32 + size) });
  }
  if (pieces.length === 0) throw new Error(`${name}: no block for the RP2040's flash`);
  return pieces;
}

// Programs the pieces into rp2040js's flash array (erased first, as a drag-and-drop would leave it).
export function loadUf2(rp2040, data, name) {
  rp2040.flash.fill(0xff);
  for (const { offset, bytes } of readUf2(data, name)) rp2040.flash.set(bytes, offset);
}
