#!/usr/bin/env python3
"""The viewer page in a real browser: headless Chromium opens the self-contained page of an exported
scene from file://, as a user double-clicking it would, and the page's own self-test reports what it
drew (viewer/viewer.js, #selftest=1): every node of the model loaded (counted against the counts
`graspsynth export` embedded), the hand is drawn (the picture with the hand differs from the picture
with the hand hidden where the hand projects, and nowhere else), and switching grasps changes the
picture, and the object samples (export --samples) loaded and drawn. Also the contact sheet and
two fixed views render a picture that is not blank.

  viewer_test.py GRASPSYNTH SOURCE_DIR WORK_DIR

Exits 77 (CTest's skip) with a message when Chromium is not installed; scripts/setup.sh installs it.
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys

SKIP = 77


def chromium():
    for name in (os.environ.get('GRASPSYNTH_CHROMIUM', ''), 'chromium', 'chromium-browser', 'google-chrome'):
        if name and shutil.which(name):
            return shutil.which(name)
    return None


def browser_args(browser, work):
    # --no-sandbox only because Chromium refuses to start its sandbox as root (CI runs as root).
    args = [browser, '--headless=new', '--user-data-dir=' + os.path.join(work, 'profile'), '--no-first-run']
    if os.geteuid() == 0:
        args.append('--no-sandbox')
    return args


def main():
    graspsynth, source, work = sys.argv[1:4]
    browser = chromium()
    if not browser:
        print('SKIP: Chromium is not installed (Debian package chromium; scripts/setup.sh installs it), '
              'so the viewer was not tested in a browser')
        return SKIP
    os.makedirs(work, exist_ok=True)
    scene = os.path.join(source, 'scenes', '4B-seed7.yaml')
    grasps = os.path.join(work, 'grasps.json')
    page = os.path.join(work, 'viewer.html')
    r = subprocess.run([graspsynth, 'run', scene, '--out', grasps], capture_output=True, text=True)
    if r.returncode != 0:
        print('FAIL: graspsynth run: ' + r.stderr[-2000:])
        return 1
    # Two grasps keep the page small (software WebGL is slow): the first and the one whose hand
    # root is farthest from it, so that switching between them must change the picture.
    with open(grasps) as f:
        planned = [g for g in json.load(f)['grasps'] if 'root_pose' in g]
    first = planned[0]
    far = max(planned[1:], key=lambda g: math.dist(g['root_pose']['position'], first['root_pose']['position']))
    r = subprocess.run([graspsynth, 'export', scene, grasps, '--rank', '%d,%d' % (first['rank'], far['rank']), '--samples',
                        '--threads', '2', '--html', page], capture_output=True, text=True)
    if r.returncode != 0:
        print('FAIL: graspsynth export --html: ' + r.stderr)
        return 1
    print(r.stdout.strip())

    url = 'file://' + os.path.abspath(page) + '#selftest=1'
    r = subprocess.run(browser_args(browser, work) + ['--virtual-time-budget=30000', '--window-size=800,600', '--dump-dom', url],
                       capture_output=True, text=True, timeout=300)
    m = re.search(r'<pre id="selftest"[^>]*>([^<]*)</pre>', r.stdout)
    if not m or not m.group(1).strip():
        print('FAIL: the page wrote no self-test result (exit %d); the browser said:\n%s' % (r.returncode, r.stderr[-3000:]))
        status = re.search(r'<div id="status"[^>]*>([^<]*)<', r.stdout)
        if status:
            print('page status: ' + status.group(1))
        return 1
    result = json.loads(m.group(1).replace('&quot;', '"').replace('&amp;', '&'))
    print('rendered %dx%d' % (result['width'], result['height']))
    for c in result['checks']:
        print('  %-17s %s  %s' % (c['name'], 'ok  ' if c['ok'] else 'FAIL', c['detail']))
    ok = result['ok'] and len(result['checks']) >= 8 and not any(c.get('skipped') for c in result['checks'])

    # Screenshots of the fixed views and the contact sheet: each must hold more than the background.
    for fragment in ('view=front&hide=panel', 'view=approach&hide=panel&samples=concm', 'sheet=1&hide=panel'):
        png = os.path.join(work, re.sub(r'[^a-z]+', '-', fragment) + '.png')
        if os.path.exists(png):
            os.remove(png)
        subprocess.run(browser_args(browser, work) + ['--virtual-time-budget=20000', '--window-size=640,480',
                                                      '--screenshot=' + png, 'file://' + os.path.abspath(page) + '#' + fragment],
                       capture_output=True, text=True, timeout=300)
        size = os.path.getsize(png) if os.path.exists(png) else 0
        # A blank 640x480 PNG compresses to well under 5 kB; a drawn scene does not.
        good = size > 20000
        print('  %-17s %s  %s: %d bytes' % ('#' + fragment.split('&')[0], 'ok  ' if good else 'FAIL', os.path.basename(png), size))
        ok = ok and good
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
