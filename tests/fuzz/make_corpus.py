#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpus (tests/fuzz/corpus/TARGET/) from the repository's own files
and a few tiny meshes, one per format the mesh reader is fuzzed in. Run from anywhere; rerun when
the bundled files change (the files it writes are committed):

  tests/fuzz/make_corpus.py

A target that reads several kinds of file takes a first byte that picks the kind (see each
fuzz_TARGET.cc); the seeds carry it.
"""
import base64
import json
import os
import shutil
import struct

import yaml

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
corpus = os.path.join(here, 'corpus')


def read(relative):
    with open(os.path.join(root, relative), 'rb') as f:
        return f.read()


def seed(target, name, data):
    os.makedirs(os.path.join(corpus, target), exist_ok=True)
    with open(os.path.join(corpus, target, name), 'wb') as f:
        f.write(data)


# A tetrahedron, 5 cm, in every format.
V = [(0, 0, 0), (0.05, 0, 0), (0, 0.05, 0), (0, 0, 0.05)]
F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def obj():
    return ''.join('v %g %g %g\n' % v for v in V).encode() + ''.join('f %d %d %d\n' % tuple(i + 1 for i in f) for f in F).encode()


def stl():
    out = b'graspsynth fuzz seed'.ljust(80, b' ') + struct.pack('<I', len(F))
    for f in F:
        out += struct.pack('<3f', 0, 0, 0) + b''.join(struct.pack('<3f', *V[i]) for i in f) + struct.pack('<H', 0)
    return out


def ply():
    head = 'ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\n' \
           'element face %d\nproperty list uchar int vertex_indices\nend_header\n' % (len(V), len(F))
    return (head + ''.join('%g %g %g\n' % v for v in V) + ''.join('3 %d %d %d\n' % f for f in F)).encode()


def gltf_parts():
    positions = b''.join(struct.pack('<3f', *v) for v in V)
    indices = b''.join(struct.pack('<3H', *f) for f in F)
    buffer = positions + indices
    doc = {'asset': {'version': '2.0'}, 'scene': 0, 'scenes': [{'nodes': [0]}], 'nodes': [{'mesh': 0}],
           'meshes': [{'primitives': [{'attributes': {'POSITION': 0}, 'indices': 1}]}],
           'accessors': [{'bufferView': 0, 'componentType': 5126, 'count': len(V), 'type': 'VEC3',
                          'min': [0, 0, 0], 'max': [0.05, 0.05, 0.05]},
                         {'bufferView': 1, 'componentType': 5123, 'count': 3 * len(F), 'type': 'SCALAR'}],
           'bufferViews': [{'buffer': 0, 'byteOffset': 0, 'byteLength': len(positions)},
                           {'buffer': 0, 'byteOffset': len(positions), 'byteLength': len(indices)}],
           'buffers': [{'byteLength': len(buffer)}]}
    return doc, buffer


def gltf():
    doc, buffer = gltf_parts()
    doc['buffers'][0]['uri'] = 'data:application/octet-stream;base64,' + base64.b64encode(buffer).decode()
    return json.dumps(doc).encode()


def glb():
    doc, buffer = gltf_parts()
    text = json.dumps(doc).encode()
    text += b' ' * (-len(text) % 4)
    buffer += b'\0' * (-len(buffer) % 4)
    body = struct.pack('<II', len(text), 0x4E4F534A) + text + struct.pack('<II', len(buffer), 0x004E4942) + buffer
    return struct.pack('<III', 0x46546C67, 2, 12 + len(body)) + body


def dae():
    positions = ' '.join('%g %g %g' % v for v in V)
    indices = ' '.join('%d %d %d' % f for f in F)
    return ('<?xml version="1.0"?>\n<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">\n'
            '<asset><unit meter="1"/><up_axis>Z_UP</up_axis></asset>\n'
            '<library_geometries><geometry id="t"><mesh>\n'
            '<source id="p"><float_array id="pa" count="%d">%s</float_array>\n'
            '<technique_common><accessor source="#pa" count="%d" stride="3"><param name="X" type="float"/>'
            '<param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>\n'
            '<vertices id="v"><input semantic="POSITION" source="#p"/></vertices>\n'
            '<triangles count="%d"><input semantic="VERTEX" source="#v" offset="0"/><p>%s</p></triangles>\n'
            '</mesh></geometry></library_geometries>\n'
            '<library_visual_scenes><visual_scene id="s"><node><instance_geometry url="#t"/></node></visual_scene></library_visual_scenes>\n'
            '<scene><instance_visual_scene url="#s"/></scene>\n</COLLADA>\n'
            % (3 * len(V), positions, len(V), len(F), indices)).encode()


def main():
    shutil.rmtree(corpus, ignore_errors=True)
    # scene: every bundled scene (read as if it sat in scenes/), the generated ones cut to their
    # first two obstacles: a seed must load well within the 2 s hang limit under the sanitizers.
    for name in sorted(os.listdir(os.path.join(root, 'scenes'))):
        if not name.endswith('.yaml'):
            continue
        data = read('scenes/' + name)
        if name.startswith('4'):
            scene = yaml.safe_load(data)
            scene['obstacles'] = scene['obstacles'][:2]
            data = yaml.safe_dump(scene, sort_keys=False, default_flow_style=None).encode()
        seed('scene', name, data)
    # hand: byte 0 (even) + a sidecar naming the bundled Barrett files; byte 1 (odd) + a URDF.
    sidecar = read('hands/barrett/barrett.yaml').replace(b'urdf: barrett.urdf', b'urdf: hands/barrett/barrett.urdf')
    sidecar = sidecar.replace(b'preshapes: preshapes.yaml', b'preshapes: hands/barrett/preshapes.yaml')
    seed('hand', 'barrett-sidecar', b'\0' + sidecar)
    seed('hand', 'barrett-urdf', b'\1' + read('hands/barrett/barrett.urdf'))
    # config: byte 0 params, 1 preshapes (of the Barrett hand), 2 protocol.
    for name in ('paper.yaml', 'frozen.yaml', 'glpk.yaml', 'quick-params.yaml'):
        seed('config', 'params-' + name, b'\0' + read('configs/' + name))
    preshapes = read('hands/barrett/preshapes.yaml').replace(b'hand: barrett.yaml', b'hand: hands/barrett/barrett.yaml')
    seed('config', 'preshapes-barrett.yaml', b'\1' + preshapes)
    for name in ('protocol.yaml', 'quick.yaml', 'golden.yaml'):
        seed('config', 'protocol-' + name, b'\2' + read('configs/' + name))
    # mesh: byte k picks .obj .stl .ply .gltf .glb .dae; the tetrahedron in each, and two bundled OBJs.
    for k, (name, data) in enumerate([('tetra.obj', obj()), ('tetra.stl', stl()), ('tetra.ply', ply()),
                                      ('tetra.gltf', gltf()), ('tetra.glb', glb()), ('tetra.dae', dae())]):
        seed('mesh', name, bytes([k]) + data)
    for name in ('box_big_1.obj', 't_shape_pieces.obj'):
        seed('mesh', name, b'\0' + read('scenes/objects/' + name))
    # grasp_file: the io test's grasp file.
    seed('grasp_file', 'grasps.json', read('tests/data/io/grasps.json'))
    # raw_rows: byte 1 + raw rows of each version, byte 0 + a bench context.
    for name in ('raw-rows.csv', 'raw-rows-v1.csv', 'raw-rows-v2.csv'):
        seed('raw_rows', name, b'\1' + read('tests/data/io/' + name))
    seed('raw_rows', 'bench.yaml', b'\0' + read('tests/data/io/bench.yaml'))
    count = sum(len(files) for _, _, files in os.walk(corpus))
    print('wrote %d seeds in %s' % (count, corpus))


if __name__ == '__main__':
    main()
