#!/usr/bin/env python3
"""A flash image as UF2 (https://github.com/microsoft/uf2), the format the RP2040's boot ROM takes
over USB mass storage: 512-byte blocks, each carrying 256 bytes for one flash address.

usage: uf2.py IMAGE.bin OUT.uf2 [--base 0x10000000] [--family 0xe48bff56]
"""
import argparse
import os
import struct

MAGIC_START0, MAGIC_START1, MAGIC_END = 0x0A324655, 0x9E5D5157, 0x0AB16F30
FLAG_FAMILY_ID = 0x00002000  # the file-size word holds a family id instead
FAMILY_RP2040 = 0xE48BFF56
FLASH_BASE_RP2040 = 0x10000000
BLOCK_BYTES, PAYLOAD_BYTES, DATA_BYTES = 512, 256, 476
HEADER = struct.Struct('<8I')  # magic, magic, flags, address, payload size, block, blocks, family


def to_uf2(image, base, family):
    blocks = (len(image) + PAYLOAD_BYTES - 1) // PAYLOAD_BYTES
    out = bytearray()
    for k in range(blocks):
        payload = image[k * PAYLOAD_BYTES:(k + 1) * PAYLOAD_BYTES].ljust(PAYLOAD_BYTES, b'\0')
        out += HEADER.pack(MAGIC_START0, MAGIC_START1, FLAG_FAMILY_ID, base + k * PAYLOAD_BYTES, PAYLOAD_BYTES, k,
                           blocks, family)
        out += payload.ljust(DATA_BYTES, b'\0') + struct.pack('<I', MAGIC_END)
    return bytes(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('image')
    parser.add_argument('out')
    parser.add_argument('--base', type=lambda s: int(s, 0), default=FLASH_BASE_RP2040)
    parser.add_argument('--family', type=lambda s: int(s, 0), default=FAMILY_RP2040)
    args = parser.parse_args()
    with open(args.image, 'rb') as f:
        image = f.read()
    if not image:
        parser.error(f'{args.image}: empty image')
    with open(args.out + '.tmp', 'wb') as f:
        f.write(to_uf2(image, args.base, args.family))
    os.replace(args.out + '.tmp', args.out)


if __name__ == '__main__':
    main()
