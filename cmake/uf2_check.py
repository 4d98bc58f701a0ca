#!/usr/bin/env python3
"""Reads an RP2040 UF2 back and checks it is what the boot ROM will flash and boot: every block's
magic numbers, flags, family and payload size, block numbers 0..n-1 with n in every block,
addresses contiguous from the start of flash, boot2 (the first 256 bytes) with a valid CRC, and
the vector table boot2 enters through (0x10000100): a stack pointer in SRAM, a Thumb reset
handler inside the image.

usage: uf2_check.py FILE.uf2 [--expect-bytes-of IMAGE.bin]   (the image it was made from: its size gives
       the block count)
Exit 0 and a one-line summary, or 1 and what is wrong, naming the block.
"""
import argparse
import os
import struct
import sys

import rp2040_boot2
import uf2


SRAM_START, SRAM_END = 0x20000000, 0x20042000  # 264 KiB


class Bad(Exception):
    pass


def check(data, expect_bytes=None):
    if not data or len(data) % uf2.BLOCK_BYTES != 0:
        raise Bad(f'{len(data)} bytes is not a whole number of {uf2.BLOCK_BYTES}-byte blocks')
    count = len(data) // uf2.BLOCK_BYTES
    if expect_bytes is not None and count != (expect_bytes + uf2.PAYLOAD_BYTES - 1) // uf2.PAYLOAD_BYTES:
        raise Bad(f'{count} blocks for a {expect_bytes}-byte image')
    flash = bytearray()
    for k in range(count):
        block = data[k * uf2.BLOCK_BYTES:(k + 1) * uf2.BLOCK_BYTES]
        m0, m1, flags, address, size, number, blocks, family = uf2.HEADER.unpack_from(block)
        (end,) = struct.unpack_from('<I', block, uf2.BLOCK_BYTES - 4)
        if (m0, m1, end) != (uf2.MAGIC_START0, uf2.MAGIC_START1, uf2.MAGIC_END):
            raise Bad(f'block {k}: bad magic numbers')
        if flags != uf2.FLAG_FAMILY_ID or family != uf2.FAMILY_RP2040:
            raise Bad(f'block {k}: flags 0x{flags:08x}, family 0x{family:08x}; want the RP2040 family id')
        if size != uf2.PAYLOAD_BYTES:
            raise Bad(f'block {k}: payload of {size} bytes, want {uf2.PAYLOAD_BYTES}')
        if number != k or blocks != count:
            raise Bad(f'block {k}: numbered {number} of {blocks}, want {k} of {count}')
        if address != uf2.FLASH_BASE_RP2040 + k * uf2.PAYLOAD_BYTES:
            raise Bad(f'block {k}: address 0x{address:08x} breaks the contiguous run '
                      f'from 0x{uf2.FLASH_BASE_RP2040:08x}')
        flash += block[uf2.HEADER.size:uf2.HEADER.size + size]
    boot2 = bytes(flash[:rp2040_boot2.BLOCK_BYTES])
    stored = int.from_bytes(boot2[rp2040_boot2.CODE_BYTES:], 'little')
    computed = rp2040_boot2.crc32_mpeg2(boot2[:rp2040_boot2.CODE_BYTES])
    if stored != computed:
        raise Bad(f'boot2 CRC 0x{stored:08x} stored, 0x{computed:08x} computed: the boot ROM would not boot it')
    vectors = uf2.FLASH_BASE_RP2040 + rp2040_boot2.BLOCK_BYTES
    if len(flash) < rp2040_boot2.BLOCK_BYTES + 8:
        raise Bad('no vector table after boot2')
    stack, reset = struct.unpack_from('<2I', flash, rp2040_boot2.BLOCK_BYTES)
    if not SRAM_START < stack <= SRAM_END or stack % 8 != 0:
        raise Bad(f'vector table: initial stack pointer 0x{stack:08x} is not an 8-byte aligned SRAM address')
    if reset & 1 == 0 or not vectors <= reset - 1 < uf2.FLASH_BASE_RP2040 + count * uf2.PAYLOAD_BYTES:
        raise Bad(f'vector table: reset handler 0x{reset:08x} is not a Thumb address inside the image')
    return count, computed


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('file')
    parser.add_argument('--expect-bytes-of', metavar='IMAGE')
    args = parser.parse_args()
    with open(args.file, 'rb') as f:
        data = f.read()
    expect = os.path.getsize(args.expect_bytes_of) if args.expect_bytes_of else None
    try:
        count, crc = check(data, expect)
    except Bad as e:
        sys.exit(f'{args.file}: {e}')
    print(f'{args.file}: {count} blocks from 0x{uf2.FLASH_BASE_RP2040:08x}, boot2 CRC 0x{crc:08x} valid')


if __name__ == '__main__':
    main()
