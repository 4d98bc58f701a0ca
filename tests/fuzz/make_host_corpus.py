#!/usr/bin/env python3
"""Writes the seed corpora of the host's fuzz targets (kept in the repository; rerun after a
protocol or format change). Small valid inputs in each target's format, and a few broken ones.

link/:   a board's answers, in fuzz_link's format: 4 setup bytes, then records of u8 type, u8 flags,
         u8 how, u16 length, payload; whole resident and streaming sessions, and the refusals.
obj/:    OBJ text, a NUL, MTL text: the project's Cornell box (scenes/), a lamp over a floor.
mesher/: the patch-size byte, then an obj/ input.
gltf/:   .gltf JSON, a NUL, buffer.bin; the same floor and lamp as .glb.
uf2/:    an RP2040 UF2 of a two-block image the checker accepts (boot2 with its CRC, a vector
         table), and copies broken one way each.
The scenes under ../shared/scenes are not copied here (they are read in place): scripts/fuzz adds
them to the obj and mesher runs' seeds at run time.
"""
import json, pathlib, struct, sys

here = pathlib.Path(__file__).parent
root = here.parent.parent
sys.path.insert(0, str(root / 'cmake'))
import rp2040_boot2, uf2  # noqa: E402

PROTOCOL_VERSION = 2
HELLO_REPLY, OK, ERROR, STATUS_REPLY, RESULT = 0x81, 0x82, 0x83, 0x84, 0x85
NEED_COLUMN, SOLVING, DONE = 2, 3, 4


def write(target, name, data):
    folder = here / 'corpus' / target
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_bytes(data)


def record(kind, payload=b'', flags=0, how=0):
    return struct.pack('<BBBH', kind, flags, how, len(payload)) + payload


def hello(name=b'fuzzboard', version=PROTOCOL_VERSION, arena=12288, channels=3, payload=512):
    return struct.pack('<HBBBI16sIBHBI', version, 0, 1, 0, 0x1234, name, arena, channels, payload, 1, 0x5EED)


def status(state, shooter=0, following=0xFFFF, received=0, following_received=0, shots=0):
    return struct.pack('<BHHHHIQQqIBB', state, shooter, following, received, following_received, shots, 1000, 0, 0, 0, 0, 0)


def result(first, count, channels=1):
    return struct.pack('<HHB', first, count, channels) + b''.join(struct.pack('<I', 100 + k) for k in range(count * channels))


def link_corpus():
    setup_resident = bytes([1, 0, 1, 0])  # 2 patches, 1 channel, resident
    resident = [record(HELLO_REPLY, hello()), record(OK), record(OK), record(OK), record(OK),
                record(STATUS_REPLY, status(SOLVING)), record(STATUS_REPLY, status(DONE, shots=2)),
                record(RESULT, result(0, 2))]
    write('link', 'resident-session', setup_resident + b''.join(resident))
    # Streaming, lookahead: the target asks for column 0, then 1, then is done.
    setup_streaming = bytes([1, 0, 2, 1])
    streaming = [record(HELLO_REPLY, hello()), record(OK), record(OK),
                 record(STATUS_REPLY, status(NEED_COLUMN, 0, 1)), record(STATUS_REPLY, status(NEED_COLUMN, 1, 0xFFFF, 0)),
                 record(STATUS_REPLY, status(SOLVING, 1, 0xFFFF, 2)), record(STATUS_REPLY, status(DONE, shots=2)),
                 record(RESULT, result(0, 2))]
    write('link', 'streaming-session', setup_streaming + b''.join(streaming))
    # Three channels, small frames: several PATCHES and READ_RESULT runs.
    # 40 bytes: one patch record per PATCHES, a whole column per COLUMN, two patches per RESULT.
    small = [record(HELLO_REPLY, hello(payload=40)), record(OK)] + [record(OK)] * 3 + [record(OK)] * 3 + \
            [record(STATUS_REPLY, status(DONE, shots=1)), record(RESULT, result(0, 2, 3)), record(RESULT, result(2, 1, 3))]
    write('link', 'small-frames', bytes([2, 1, 1, 0]) + b''.join(small))
    write('link', 'other-version', setup_resident + record(HELLO_REPLY, hello(version=PROTOCOL_VERSION + 1)))
    write('link', 'refused-version', setup_resident + record(ERROR, struct.pack('<BHI', 7, 0, 1)))
    write('link', 'reset-mid-scene', setup_resident + record(HELLO_REPLY, hello()) + record(OK) +
          record(ERROR, struct.pack('<BHI', 6, 0, 0x1111)) + b''.join(resident))
    write('link', 'stale-and-damaged', setup_resident + record(HELLO_REPLY, hello(), how=1) +
          record(HELLO_REPLY, hello(), how=2) + record(0, b'\x00', flags=1) + record(HELLO_REPLY, hello(), how=0x30))


def floor_and_lamp_obj():
    obj = (b'mtllib scene.mtl\n'
           b'v 0 0 0\nv 0 0 1\nv 1 0 1\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 1 1 1\nv 0 1 1\n'
           b'o floor\nusemtl white\nf 1 2 3 4\no lamp\nusemtl light\nf 5 6 7\nf 5 7 8\n')
    mtl = b'newmtl white\nKd 0.7 0.7 0.7\nnewmtl light\nKd 0.8 0.8 0.8\nKe 4 4 4\n'
    return obj, mtl


def obj_corpus():
    box = (root / 'scenes' / 'cornell-box.obj').read_bytes().replace(b'mtllib cornell-box.mtl', b'mtllib scene.mtl')
    box_mtl = (root / 'scenes' / 'cornell-box.mtl').read_bytes()
    obj, mtl = floor_and_lamp_obj()
    inputs = {'cornell-box': box + b'\0' + box_mtl, 'floor-and-lamp': obj + b'\0' + mtl,
              'floor-and-lamp-no-mtl': obj, 'cornell-box-truncated': box[:len(box) // 2] + b'\0' + box_mtl[:200],
              'relative-indices': b'v 0 0 0\nv 1 0 0\nv 1 1 0\nf -3 -2 -1\nf -4 -2 -1\n'}
    for name, data in inputs.items():
        write('obj', name, data)
    for name in ('cornell-box', 'floor-and-lamp'):
        write('mesher', name, bytes([15]) + inputs[name])
    write('mesher', 'floor-and-lamp-fine', bytes([3]) + inputs['floor-and-lamp'])


def gltf_corpus():
    positions = [0, 0, 0, 0, 0, 1, 1, 0, 1, 1, 0, 0, 0, 1, 0, 1, 1, 0, 1, 1, 1, 0, 1, 1]
    indices = [0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7]
    buffer = struct.pack('<24f', *positions) + struct.pack('<12H', *indices)
    model = {
        'asset': {'version': '2.0'}, 'extensionsUsed': ['KHR_materials_emissive_strength'], 'scene': 0,
        'scenes': [{'nodes': [0, 1]}],
        'nodes': [{'name': 'room', 'mesh': 0, 'translation': [0, 0, -2]}, {'name': 'eye', 'camera': 0, 'translation': [0.5, 0.5, 3]}],
        'cameras': [{'type': 'perspective', 'perspective': {'yfov': 0.8, 'aspectRatio': 1.5, 'znear': 0.1}}],
        'materials': [{'name': 'floor', 'pbrMetallicRoughness': {'baseColorFactor': [0.5, 0.6, 0.7, 1.0]}},
                      {'name': 'lamp', 'emissiveFactor': [1.0, 0.5, 0.25],
                       'extensions': {'KHR_materials_emissive_strength': {'emissiveStrength': 4.0}}}],
        'meshes': [{'primitives': [{'attributes': {'POSITION': 0}, 'indices': 1, 'material': 0},
                                   {'attributes': {'POSITION': 0}, 'indices': 2, 'material': 1}]}],
        'buffers': [{'uri': 'buffer.bin', 'byteLength': len(buffer)}],
        'bufferViews': [{'buffer': 0, 'byteOffset': 0, 'byteLength': 96}, {'buffer': 0, 'byteOffset': 96, 'byteLength': 24}],
        'accessors': [{'bufferView': 0, 'componentType': 5126, 'count': 8, 'type': 'VEC3', 'min': [0, 0, 0], 'max': [1, 1, 1]},
                      {'bufferView': 1, 'componentType': 5123, 'count': 6, 'type': 'SCALAR'},
                      {'bufferView': 1, 'byteOffset': 12, 'componentType': 5123, 'count': 6, 'type': 'SCALAR'}],
    }
    text = json.dumps(model, separators=(',', ':')).encode()
    write('gltf', 'floor-and-lamp', text + b'\0' + buffer)
    write('gltf', 'floor-and-lamp-short-buffer', text + b'\0' + buffer[:50])
    sparse = dict(model, accessors=[dict(model['accessors'][0], sparse={
        'count': 1, 'indices': {'bufferView': 1, 'componentType': 5123}, 'values': {'bufferView': 0}})] + model['accessors'][1:])
    write('gltf', 'sparse-accessor', json.dumps(sparse, separators=(',', ':')).encode() + b'\0' + buffer)
    # GLB: header, JSON chunk (padded with spaces), BIN chunk.
    binary = dict(model, buffers=[{'byteLength': len(buffer)}])
    chunk = json.dumps(binary, separators=(',', ':')).encode()
    chunk += b' ' * (-len(chunk) % 4)
    body = struct.pack('<I4s', len(chunk), b'JSON') + chunk + struct.pack('<I4s', len(buffer), b'BIN\0') + buffer
    write('gltf', 'floor-and-lamp.glb', struct.pack('<4sII', b'glTF', 2, 12 + len(body)) + body)


def uf2_corpus():
    boot2 = rp2040_boot2.with_checksum(bytes([0x00, 0xBF]) * 8)  # Thumb NOPs
    vectors = struct.pack('<2I', 0x20042000, 0x10000109)
    image = boot2 + vectors + bytes(40)
    good = uf2.to_uf2(image, uf2.FLASH_BASE_RP2040, uf2.FAMILY_RP2040)
    write('uf2', 'two-blocks', good)

    def broken(offset, value):
        out = bytearray(good)
        struct.pack_into('<I', out, offset, value)
        return bytes(out)
    write('uf2', 'bad-family', broken(512 + 28, 0))
    write('uf2', 'bad-number', broken(512 + 20, 0))
    write('uf2', 'bad-crc', broken(32 + 100, 0xFFFFFFFF))
    write('uf2', 'bad-stack', broken(512 + 32, 0x10000000))
    write('uf2', 'truncated', good[:700])


link_corpus()
obj_corpus()
gltf_corpus()
uf2_corpus()
