"""A second, independent reader of binary glTF 2.0 (.glb) files for the export tests.

It shares no code with the writer (tinygltf, lib/export): the container is parsed with struct and
json by the rules of the glTF 2.0 specification (section 4.4, "GLB file format specification"), and
the node tree, accessors and world transforms are rebuilt here.
"""
import json
import math
import struct

GLB_MAGIC = 0x46546C67  # 'glTF'
CHUNK_JSON = 0x4E4F534A
CHUNK_BIN = 0x004E4942
COMPONENT = {5120: ('b', 1), 5121: ('B', 1), 5122: ('h', 2), 5123: ('H', 2), 5125: ('I', 4), 5126: ('f', 4)}
WIDTH = {'SCALAR': 1, 'VEC2': 2, 'VEC3': 3, 'VEC4': 4, 'MAT4': 16}
MODE_LINES, MODE_TRIANGLES = 1, 4


class GlbError(Exception):
    pass


def _mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def _node_matrix(node):
    if 'matrix' in node:
        m = node['matrix']  # column-major
        return [[m[c * 4 + r] for c in range(4)] for r in range(4)]
    t = node.get('translation', [0, 0, 0])
    x, y, z, w = node.get('rotation', [0, 0, 0, 1])
    s = node.get('scale', [1, 1, 1])
    n = math.sqrt(x * x + y * y + z * z + w * w)
    if abs(n - 1) > 1e-5:
        raise GlbError('node %r: rotation quaternion has norm %g, not 1' % (node.get('name'), n))
    r = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
         [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
         [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    return [[r[i][0] * s[0], r[i][1] * s[1], r[i][2] * s[2], t[i]] for i in range(3)] + [[0, 0, 0, 1]]


def apply(m, p):
    return [m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3] for i in range(3)]


class Glb:
    def __init__(self, data):
        if len(data) < 12:
            raise GlbError('shorter than the 12-byte header')
        magic, version, length = struct.unpack_from('<III', data, 0)
        if magic != GLB_MAGIC or version != 2:
            raise GlbError('not a glTF 2.0 binary (magic %#x, version %d)' % (magic, version))
        if length != len(data):
            raise GlbError('header length %d, file %d bytes' % (length, len(data)))
        chunks, offset = [], 12
        while offset < length:
            size, kind = struct.unpack_from('<II', data, offset)
            if size % 4:
                raise GlbError('chunk of %d bytes is not 4-byte aligned' % size)
            chunks.append((kind, data[offset + 8:offset + 8 + size]))
            offset += 8 + size
        if offset != length or not chunks or chunks[0][0] != CHUNK_JSON:
            raise GlbError('the first chunk must be JSON and the chunks must fill the file')
        self.gltf = json.loads(chunks[0][1].decode('utf-8').rstrip(' '))
        self.bin = chunks[1][1] if len(chunks) > 1 and chunks[1][0] == CHUNK_BIN else b''
        if self.gltf.get('asset', {}).get('version') != '2.0':
            raise GlbError('asset.version must be "2.0"')
        buffers = self.gltf.get('buffers', [])
        if buffers and buffers[0].get('byteLength', 0) > len(self.bin):
            raise GlbError('buffer 0 is %d bytes, the BIN chunk %d' % (buffers[0]['byteLength'], len(self.bin)))
        self.nodes = self.gltf.get('nodes', [])
        self.by_name = {}
        for i, n in enumerate(self.nodes):
            name = n.get('name')
            if name is None:
                raise GlbError('node %d has no name' % i)
            if name in self.by_name:
                raise GlbError('node name %r is not unique' % name)
            self.by_name[name] = i
        self.parent = {}
        for i, n in enumerate(self.nodes):
            for c in n.get('children', []):
                if c in self.parent:
                    raise GlbError('node %d has two parents' % c)
                self.parent[c] = i
        roots = self.gltf['scenes'][self.gltf.get('scene', 0)]['nodes']
        reached, stack = set(), list(roots)
        while stack:
            i = stack.pop()
            if i in reached:
                raise GlbError('the node graph has a cycle at node %d' % i)
            reached.add(i)
            stack.extend(self.nodes[i].get('children', []))
        if len(reached) != len(self.nodes):
            raise GlbError('%d nodes are not reached from the scene' % (len(self.nodes) - len(reached)))

    def accessor(self, index):
        """The accessor's elements as lists of numbers, bounds and min/max checked."""
        a = self.gltf['accessors'][index]
        view = self.gltf['bufferViews'][a['bufferView']]
        fmt, size = COMPONENT[a['componentType']]
        width = WIDTH[a['type']]
        stride = view.get('byteStride', size * width)
        start = view.get('byteOffset', 0) + a.get('byteOffset', 0)
        end = start + stride * (a['count'] - 1) + size * width
        if a['count'] and end > view.get('byteOffset', 0) + view['byteLength']:
            raise GlbError('accessor %d runs past its buffer view' % index)
        out = [list(struct.unpack_from('<' + fmt * width, self.bin, start + k * stride)) for k in range(a['count'])]
        if 'min' in a and 'max' in a:
            for e in out:
                for c in range(width):
                    if not (a['min'][c] - 1e-6 <= e[c] <= a['max'][c] + 1e-6):
                        raise GlbError('accessor %d: element outside its min/max' % index)
        return out

    def primitive_counts(self, mesh_index):
        """(triangles, line segments) of a mesh, every primitive's indices checked against its vertices."""
        triangles = lines = 0
        for p in self.gltf['meshes'][mesh_index]['primitives']:
            vertices = self.gltf['accessors'][p['attributes']['POSITION']]['count']
            indices = [e[0] for e in self.accessor(p['indices'])] if 'indices' in p else list(range(vertices))
            if indices and max(indices) >= vertices:
                raise GlbError('mesh %d: an index past its %d vertices' % (mesh_index, vertices))
            mode = p.get('mode', MODE_TRIANGLES)
            if mode == MODE_TRIANGLES:
                if len(indices) % 3:
                    raise GlbError('mesh %d: %d indices do not make triangles' % (mesh_index, len(indices)))
                triangles += len(indices) // 3
            elif mode == MODE_LINES:
                lines += len(indices) // 2
        return triangles, lines

    def triangles(self, mesh_index):
        """The mesh's triangles as vertex triples, in the mesh's frame."""
        out = []
        for p in self.gltf['meshes'][mesh_index]['primitives']:
            if p.get('mode', MODE_TRIANGLES) != MODE_TRIANGLES:
                continue
            v = self.accessor(p['attributes']['POSITION'])
            idx = [e[0] for e in self.accessor(p['indices'])]
            out += [(v[idx[k]], v[idx[k + 1]], v[idx[k + 2]]) for k in range(0, len(idx), 3)]
        return out

    def world_matrix(self, index):
        m = _node_matrix(self.nodes[index])
        while index in self.parent:
            index = self.parent[index]
            m = _mat_mul(_node_matrix(self.nodes[index]), m)
        return m

    def children_names(self, name):
        return [self.nodes[c]['name'] for c in self.nodes[self.by_name[name]].get('children', [])]


def point_triangle_distance(p, a, b, c):
    """Distance from p to the triangle abc (Ericson, Real-Time Collision Detection, 5.1.5)."""
    def sub(u, v): return [u[0] - v[0], u[1] - v[1], u[2] - v[2]]
    def dot(u, v): return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
    def at(s, t): return [a[i] + s * ab[i] + t * ac[i] for i in range(3)]
    ab, ac, ap = sub(b, a), sub(c, a), sub(p, a)
    d1, d2 = dot(ab, ap), dot(ac, ap)
    if d1 <= 0 and d2 <= 0:
        q = a
    else:
        bp = sub(p, b)
        d3, d4 = dot(ab, bp), dot(ac, bp)
        cp = sub(p, c)
        d5, d6 = dot(ab, cp), dot(ac, cp)
        vc, vb, va = d1 * d4 - d3 * d2, d5 * d2 - d1 * d6, d3 * d6 - d5 * d4
        if d3 >= 0 and d4 <= d3:
            q = b
        elif vc <= 0 and d1 >= 0 and d3 <= 0:
            q = at(d1 / (d1 - d3), 0)
        elif d6 >= 0 and d5 <= d6:
            q = c
        elif vb <= 0 and d2 >= 0 and d6 <= 0:
            q = at(0, d2 / (d2 - d6))
        elif va <= 0 and d4 - d3 >= 0 and d5 - d6 >= 0:
            w = (d4 - d3) / ((d4 - d3) + (d5 - d6))
            q = [b[i] + w * (c[i] - b[i]) for i in range(3)]
        else:
            denom = 1 / (va + vb + vc)
            q = at(vb * denom, vc * denom)
    return math.sqrt(dot(sub(p, q), sub(p, q)))
