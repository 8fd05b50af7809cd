#!/usr/bin/env python3
"""End-to-end test of `graspsynth export`, read back by an independent glTF reader (glb_reader.py).

  export_test.py GRASPSYNTH SOURCE_DIR WORK_DIR

Plans scenes/4B-seed7.yaml with `graspsynth run`, exports its valid grasps and checks the .glb
against what the inputs say, not against the writer's code: the node count and triangle count the
command prints; a node per obstacle of the scene YAML and per URDF link of every grasp; the object's
triangles against its OBJ file; the grasp nodes' extras against the grasp file; every contact sphere
at the grasp file's contact position and on the surface of the link it names, as posed by the
node tree. Then the bad inputs: each exits 2 with a message and leaves the output file untouched.
"""
import json
import math
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import glb_reader  # noqa: E402

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print('FAIL: ' + message)
    return condition


def run(args, **kw):
    return subprocess.run(args, capture_output=True, text=True, **kw)


def obj_triangles(path):
    """Triangles of a Wavefront OBJ file (a polygon of n corners is n - 2 triangles)."""
    n = 0
    with open(path) as f:
        for line in f:
            if line.startswith('f '):
                n += len(line.split()) - 3
    return n


def main():
    graspsynth, source, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    scene_path = os.path.join(source, 'scenes', '4B-seed7.yaml')
    grasps_path = os.path.join(work, 'grasps-4B-seed7.json')
    glb_path = os.path.join(work, 'g.glb')
    for p in (grasps_path, glb_path):
        if os.path.exists(p):
            os.remove(p)

    r = run([graspsynth, 'run', scene_path, '--out', grasps_path])
    if not check(r.returncode == 0, 'graspsynth run failed: ' + r.stderr[-2000:]):
        return
    r = run([graspsynth, 'export', scene_path, grasps_path, '--valid', '--out', glb_path])
    if not check(r.returncode == 0, 'export failed (%d): %s' % (r.returncode, r.stderr)):
        return
    print(r.stdout.strip())
    m = re.search(r'(\d+) grasps? \(ranks([\d ]+)\), (\d+) nodes, (\d+) meshes, (\d+) triangles, (\d+) contacts', r.stdout)
    if not check(m is not None, 'export printed no counts: ' + r.stdout):
        return
    printed = dict(grasps=int(m.group(1)), ranks=[int(x) for x in m.group(2).split()], nodes=int(m.group(3)),
                   meshes=int(m.group(4)), triangles=int(m.group(5)), contacts=int(m.group(6)))

    with open(glb_path, 'rb') as f:
        glb = glb_reader.Glb(f.read())
    gltf = glb.gltf
    with open(grasps_path) as f:
        grasp_file = json.load(f)
    with open(scene_path) as f:
        scene = yaml.safe_load(f)
    urdf = ET.parse(os.path.join(source, 'hands', 'barrett', 'barrett.urdf')).getroot()
    links = [l.get('name') for l in urdf.findall('link') if l.find('collision') is not None]

    # Counts: what the command printed is what the file holds.
    check(len(glb.nodes) == printed['nodes'], 'nodes: file %d, printed %d' % (len(glb.nodes), printed['nodes']))
    check(len(gltf['meshes']) == printed['meshes'], 'meshes: file %d, printed %d' % (len(gltf['meshes']), printed['meshes']))
    triangles = sum(glb.primitive_counts(n['mesh'])[0] for n in glb.nodes if 'mesh' in n)
    check(triangles == printed['triangles'], 'triangles: file %d, printed %d' % (triangles, printed['triangles']))
    world = glb.nodes[glb.by_name['world']]
    check(world.get('extras', {}).get('counts', {}).get('nodes') == len(glb.nodes), 'world extras.counts.nodes')

    # Materials: object, clutter and hand told apart.
    materials = {m['name']: m for m in gltf.get('materials', [])}
    for name in ('object', 'clutter', 'hand', 'hand_open', 'contact'):
        check(name in materials, 'no material %r' % name)
    def material_of(node_name):
        node = glb.nodes[glb.by_name[node_name]]
        return gltf['materials'][gltf['meshes'][node['mesh']]['primitives'][0]['material']]['name']

    # The scene: the object with its OBJ's triangles, every obstacle by its YAML name.
    object_name = os.path.splitext(os.path.basename(scene['object']['mesh']))[0]
    object_nodes = [n for n in glb.nodes if n.get('extras', {}).get('role') == 'object']
    if check(len(object_nodes) == 1, 'one object node, found %d' % len(object_nodes)):
        obj = object_nodes[0]
        expected = obj_triangles(os.path.join(os.path.dirname(scene_path), scene['object']['mesh']))
        got = glb.primitive_counts(obj['mesh'])[0]
        check(got == expected, 'object %s: %d triangles, its OBJ has %d' % (obj['name'], got, expected))
        check(material_of(obj['name']) == 'object', 'object material')
    obstacle_names = [o['name'] for o in scene['obstacles']]
    check(sorted(glb.children_names('clutter')) == sorted(obstacle_names),
          'clutter nodes %s, scene obstacles %s' % (glb.children_names('clutter'), obstacle_names))
    for name in obstacle_names:
        if name in glb.by_name:
            check(material_of(name) == 'clutter', 'obstacle %s material' % name)

    # Grasps: the valid ones of the file, each a node with the file's values and every link.
    valid = [g for g in grasp_file['grasps'] if g.get('valid')]
    check(printed['ranks'] == [g['rank'] for g in valid], 'ranks %s, valid in file %s' % (printed['ranks'], [g['rank'] for g in valid]))
    check(len(glb.children_names('grasps')) == len(valid), 'grasp nodes')
    rotation = world  # world's transform turns z up into glTF's y up
    max_distance, contacts_checked = 0.0, 0
    for g in valid:
        gid = 'grasp-%d' % g['rank']
        if not check(gid in glb.by_name, 'no node ' + gid):
            continue
        extras = glb.nodes[glb.by_name[gid]].get('extras', {})
        check(extras.get('rank') == g['rank'] and extras.get('valid') is True and extras.get('reason') == g['reason'],
              gid + ' extras rank/valid/reason')
        check(abs(extras.get('epsilon', -1) - g['epsilon']) <= 1e-9 * max(1, abs(g['epsilon'])), gid + ' extras epsilon')
        check(extras.get('contacts') == len(g['contacts']), gid + ' extras contacts')
        for link in links:
            check(gid + '/' + link in glb.by_name, 'no node %s/%s' % (gid, link))
            check(gid + '/open/' + link in glb.by_name, 'no node %s/open/%s' % (gid, link))
            if gid + '/' + link in glb.by_name:
                check(material_of(gid + '/' + link) == 'hand', gid + '/' + link + ' material')
        # Contacts: at the file's position, and on the surface of the link the file names.
        world_m = glb.world_matrix(glb.by_name['world'])
        for k, c in enumerate(g['contacts']):
            name = '%s/contact-%d' % (gid, k + 1)
            if not check(name in glb.by_name, 'no node ' + name):
                continue
            at = glb_reader.apply(glb.world_matrix(glb.by_name[name]), [0, 0, 0])
            want = glb_reader.apply(world_m, c['position'])
            check(math.dist(at, want) < 1e-6, '%s at %s, the file says %s' % (name, at, want))
            link_node = glb.by_name.get(gid + '/' + c['link'])
            if not check(link_node is not None, '%s names link %s, not exported' % (name, c['link'])):
                continue
            m = glb.world_matrix(link_node)
            tris = [[glb_reader.apply(m, v) for v in t] for t in glb.triangles(glb.nodes[link_node]['mesh'])]
            d = min(glb_reader.point_triangle_distance(want, *t) for t in tris)
            max_distance = max(max_distance, d)
            contacts_checked += 1
            check(d <= 0.002, '%s is %.2f mm from the surface of %s' % (name, 1000 * d, c['link']))
    check(contacts_checked == printed['contacts'], 'contacts checked %d, printed %d' % (contacts_checked, printed['contacts']))
    print('checked %d contacts: at most %.3f mm from their link\'s exported surface' % (contacts_checked, 1000 * max_distance))

    # --samples: the object samples as two POINTS layers with a colour each; ConCM's red ones are
    # as many as the layer says are unsafe, and the count is what the command printed.
    samples_glb = os.path.join(work, 'samples.glb')
    r = run([graspsynth, 'export', scene_path, grasps_path, '--rank', str(valid[0]['rank']), '--samples', '--threads', '2',
             '--out', samples_glb])
    if check(r.returncode == 0, 'export --samples failed: ' + r.stderr):
        m = re.search(r'(\d+) samples', r.stdout)
        printed_samples = int(m.group(1)) if m else -1
        with open(samples_glb, 'rb') as f:
            sglb = glb_reader.Glb(f.read())
        for layer in ('samples/concm', 'samples/cylcm'):
            if not check(layer in sglb.by_name, 'no node ' + layer):
                continue
            node = sglb.nodes[sglb.by_name[layer]]
            prim = sglb.gltf['meshes'][node['mesh']]['primitives'][0]
            check(prim.get('mode') == 0, layer + ': not POINTS')
            points = sglb.accessor(prim['attributes']['POSITION'])
            colours = sglb.accessor(prim['attributes']['COLOR_0'])
            check(len(points) == printed_samples == len(colours) and printed_samples > 100,
                  '%s: %d points, %d colours, %d printed' % (layer, len(points), len(colours), printed_samples))
            if layer == 'samples/concm':
                red = sum(1 for c in colours if c[0] > 0.8 and c[1] < 0.2)
                check(red == node['extras']['unsafe'] and 0 < red < len(colours),
                      'ConCM: %d red samples, %d unsafe' % (red, node['extras']['unsafe']))
                print('samples: %d, %d of them unsafe (ConCM < beta)' % (len(points), red))
        check(sglb.nodes[sglb.by_name['world']]['extras']['counts']['samples'] == printed_samples, 'world extras.counts.samples')

    # --planner-yaml: poses from the grasp file, moved into robot_base, the pre-grasp pose the
    # standoff back along the hpo's z axis, and with standoff 0 every valid grasp's approach clear
    # (the validator found its open hand free of clutter there).
    def quat_matrix(q):
        w, x, y, z = q
        return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    def mat_vec(m, v):
        return [sum(m[i][k] * v[k] for k in range(3)) for i in range(3)]
    base_scene = os.path.join(work, 'with_base.yaml')
    scenes_dir = os.path.dirname(os.path.abspath(scene_path))
    with open(base_scene, 'w') as f:
        text = open(scene_path).read().replace('mesh: objects/', 'mesh: %s/objects/' % scenes_dir)
        text = text.replace('collision: objects/', 'collision: %s/objects/' % scenes_dir)
        text = text.replace('decomposition: objects/', 'decomposition: %s/objects/' % scenes_dir)
        text = text.replace('hand: ../hands/', 'hand: %s/hands/' % os.path.abspath(source))
        f.write(text + 'robot_base: {position: [0.5, -0.2, 0.1], orientation: [0.7071067811865476, 0, 0, 0.7071067811865476]}\n')
    base_R = quat_matrix([0.7071067811865476, 0, 0, 0.7071067811865476])
    base_t = [0.5, -0.2, 0.1]
    def to_base(p):
        d = [p[i] - base_t[i] for i in range(3)]
        return [sum(base_R[k][i] * d[k] for k in range(3)) for i in range(3)]  # R^T d
    for scene_file, standoff, frame in ((scene_path, '0', 'world'), (base_scene, '0.1', 'robot_base')):
        planner_path = os.path.join(work, 'planner-%s.yaml' % frame)
        r = run([graspsynth, 'export', scene_file, grasps_path, '--valid', '--planner-yaml', planner_path, '--standoff', standoff])
        if not check(r.returncode == 0, 'export --planner-yaml (%s) failed: %s' % (frame, r.stderr)):
            continue
        print(r.stdout.strip().splitlines()[-1])
        doc = yaml.safe_load(open(planner_path))
        check(doc['frame'] == frame, 'planner frame %s, expected %s' % (doc['frame'], frame))
        check(len(doc['grasps']) == len(valid), 'planner grasps')
        for entry, g in zip(doc['grasps'], valid):
            want = g['root_pose']['position'] if frame == 'world' else to_base(g['root_pose']['position'])
            check(math.dist(entry['grasp_pose']['position'], want) < 1e-9, 'rank %d grasp_pose position' % g['rank'])
            approach_w = mat_vec(quat_matrix(g['hpo']['orientation']), [0, 0, 1])
            approach = approach_w if frame == 'world' else [sum(base_R[k][i] * approach_w[k] for k in range(3)) for i in range(3)]
            check(math.dist(entry['approach_direction'], approach) < 1e-9, 'rank %d approach direction' % g['rank'])
            pre = [entry['grasp_pose']['position'][i] - float(standoff) * approach[i] for i in range(3)]
            check(math.dist(entry['pregrasp_pose']['position'], pre) < 1e-9, 'rank %d pregrasp position' % g['rank'])
            check(isinstance(g['joints'], dict) and entry['grasp_joints'] == g['joints'], 'rank %d joints' % g['rank'])
            if standoff == '0':
                check(entry['approach']['clear'] is True, 'rank %d: approach from the grasp itself blocked: %s' % (g['rank'], entry['approach']))

    # Bad input: exit 2, a message, and the output file untouched.
    def bad(name, args, needle):
        sentinel = os.path.join(work, 'bad.glb')
        with open(sentinel, 'w') as f:
            f.write('untouched')
        r = run([graspsynth, 'export'] + args + ['--out', sentinel])
        with open(sentinel) as f:
            kept = f.read() == 'untouched'
        check(r.returncode == 2, '%s: exit %d, expected 2 (%s)' % (name, r.returncode, r.stderr.strip()))
        check(needle in r.stderr, '%s: message %r lacks %r' % (name, r.stderr.strip(), needle))
        check(kept, name + ': the output file was written')
        check(not [f for f in os.listdir(work) if f.startswith('bad.glb') and f != 'bad.glb'], name + ': a temporary file was left')
        print('bad input (%s): %s' % (name, r.stderr.strip().splitlines()[0] if r.stderr.strip() else ''))

    def edited(name, change):
        with open(grasps_path) as f:
            data = json.load(f)
        change(data)
        path = os.path.join(work, name + '.json')
        with open(path, 'w') as f:
            json.dump(data, f)
        return path

    bad('rank that does not exist', [scene_path, grasps_path, '--rank', '999'], 'rank 999')
    bad('one rank of two does not exist', [scene_path, grasps_path, '--rank', '1,999'], 'rank 999')
    bad('rank that is not a number', [scene_path, grasps_path, '--rank', '1,x'], "'x' is not an integer")
    bad('grasp file of another scene', [os.path.join(source, 'scenes', '4A-seed7.yaml'), grasps_path], 'digest')
    bad('no grasps', [scene_path, edited('empty', lambda d: d.update(grasps=[]))], 'no grasps')
    bad('no valid grasp', [scene_path, edited('invalid', lambda d: [g.update(valid=False, reason='not_force_closure')
                                                                   for g in d['grasps']])], 'valid')
    bad('missing scene', [os.path.join(work, 'nowhere.yaml'), grasps_path], 'nowhere.yaml')
    bad('missing grasp file', [scene_path, os.path.join(work, 'nowhere.json')], 'nowhere.json')
    bad('standoff without planner-yaml', [scene_path, grasps_path, '--standoff', '0.1'], '--standoff goes with --planner-yaml')
    bad('negative standoff', [scene_path, grasps_path, '--planner-yaml', os.path.join(work, 'p.yaml'), '--standoff', '-1'], '--standoff')
    bad('zero threads', [scene_path, grasps_path, '--samples', '--threads', '0'], '--threads')
    bad('malformed grasp file', [scene_path, edited('malformed', lambda d: d.update(grasps='x'))], 'grasps')


if __name__ == '__main__':
    main()
    if failures:
        print('%d check(s) failed' % len(failures))
        sys.exit(1)
    print('all checks passed')
