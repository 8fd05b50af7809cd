#!/usr/bin/env python3
"""The bad-input corpus (tests/data/bad/*.case): every case runs one graspsynth command on input
that is wrong in one way and states what must happen.

  bad_input_test.py GRASPSYNTH SOURCE_DIR WORK_DIR [CASE...]

A case file opens with `key: value` lines, then holds the input files it needs, each after a line
`--- RELATIVE/PATH` (verbatim to the next such line; `--- PATH !empty` for an empty file):

  # what the case is about (comment lines are ignored)
  run: check scenes/bad.yaml         the command, split like a shell would (shlex), run in the
                                     case's folder; {src} is the source tree
  exit: 2                            the exit status it must give (2 bad input, 1 a job failure)
  message: scenes/bad.yaml:3:5: error: at 'object.pose'   a fragment stderr must contain (repeatable)
  output: not confirmed, bad_grasp   a fragment stdout must contain (repeatable; a job failure's
                                     report, exit 1, is on stdout)
  absent: out.json                   a file that must not exist afterwards (repeatable): nothing
                                     half-written
  keep: rows/raw-1-of-1.csv          a file that must be byte-identical afterwards (repeatable)
  make: directory scenes/mesh.obj    set-up steps before the run (repeatable): `directory PATH`,
        symlink-loop PATH            `symlink-loop PATH` (PATH -> PATH.loop -> PATH), `unreadable
        unreadable PATH              PATH` (mode 000; the case is skipped as root, where nothing is
        big-mesh PATH N              unreadable), `big-mesh PATH N` (an OBJ grid of N triangles),
        nan-stl PATH                 `nan-stl PATH` (binary STL with a NaN vertex), `copy FROM TO`
        copy FROM TO                 (FROM in the source tree), `truncate PATH BYTES`
        truncate PATH BYTES
  timeout: 60                        seconds before the case counts as a hang (default 30)

Each case runs in a fresh folder laid out like the repository: `scenes/objects`, `hands/barrett`,
`hands/shadow`, `hands/hrp3` and `configs` are links to the source tree's, so a case's scene under `scenes/`
resolves `objects/...` and `../hands/...` as a bundled scene does; a case's own files never go
through those links. Every case must also: not crash (no signal, no sanitizer report), name where
the problem is (the message fragments say how), and print the problem on stderr, not stdout.
"""
import os
import shlex
import shutil
import struct
import subprocess
import sys

LINKED = ['scenes/objects', 'hands/barrett', 'hands/shadow', 'hands/hrp3', 'configs']


class Case:
    def __init__(self, path):
        self.path = path
        self.name = os.path.basename(path)[:-len('.case')]
        self.run = None
        self.exit = None
        self.messages, self.outputs, self.absent, self.keep, self.make = [], [], [], [], []
        self.timeout = 30.0
        self.files = []  # (relative path, text)
        self.parse()

    def fail(self, line_no, what):
        raise SystemExit('%s:%d: %s' % (self.path, line_no, what))

    def parse(self):
        with open(self.path, encoding='utf-8') as f:
            lines = f.read().split('\n')
        i = 0
        while i < len(lines) and not lines[i].startswith('--- '):
            line = lines[i].strip()
            i += 1
            if not line or line.startswith('#'):
                continue
            key, sep, value = line.partition(':')
            value = value.strip()
            if not sep or not value:
                self.fail(i, "expected 'key: value', got '%s'" % line)
            if key == 'run':
                self.run = value
            elif key == 'exit':
                self.exit = int(value)
            elif key == 'message':
                self.messages.append(value)
            elif key == 'output':
                self.outputs.append(value)
            elif key == 'absent':
                self.absent.append(value)
            elif key == 'keep':
                self.keep.append(value)
            elif key == 'make':
                self.make.append((i, value.split()))
            elif key == 'timeout':
                self.timeout = float(value)
            else:
                self.fail(i, "unknown key '%s' (run, exit, message, output, absent, keep, make, timeout)" % key)
        if self.run is None or self.exit is None or not (self.messages or self.outputs):
            self.fail(1, 'a case needs run, exit and at least one message or output')
        while i < len(lines):
            header = lines[i][4:].split()
            i += 1
            body = []
            while i < len(lines) and not lines[i].startswith('--- '):
                body.append(lines[i])
                i += 1
            if len(header) == 2 and header[1] == '!empty':
                self.files.append((header[0], ''))
            elif len(header) == 1:
                text = '\n'.join(body)
                self.files.append((header[0], text if text.endswith('\n') or not text else text + '\n'))
            else:
                self.fail(i, "expected '--- PATH' or '--- PATH !empty'")


def inside(root, relative):
    path = os.path.normpath(os.path.join(root, relative))
    os.makedirs(os.path.dirname(path), exist_ok=True)
    real_parent = os.path.realpath(os.path.dirname(path))
    if not (real_parent + os.sep).startswith(os.path.realpath(root) + os.sep):
        raise SystemExit('%s resolves outside the case folder (through a link to the source tree?)' % relative)
    return path


def big_mesh(path, triangles):
    # A flat grid of n x n squares, two triangles each, then one more triangle for odd counts.
    n = int((triangles // 2) ** 0.5)
    with open(path, 'w') as f:
        for y in range(n + 1):
            for x in range(n + 1):
                f.write('v %.6f %.6f 0\n' % (x * 0.1 / n, y * 0.1 / n))
        for y in range(n):
            for x in range(n):
                a = y * (n + 1) + x + 1
                f.write('f %d %d %d\nf %d %d %d\n' % (a, a + 1, a + n + 2, a, a + n + 2, a + n + 1))


def nan_stl(path):
    tri = [(0.0, 0.0, 1.0), (0.0, 0.0, 0.0), (0.05, 0.0, 0.0), (0.0, float('nan'), 0.0)]
    with open(path, 'wb') as f:
        f.write(b'graspsynth bad-input corpus: a NaN vertex'.ljust(80, b' '))
        f.write(struct.pack('<I', 1))
        for v in tri:
            f.write(struct.pack('<3f', *v))
        f.write(struct.pack('<H', 0))


def set_up(case, root, src):
    for name in LINKED:
        os.makedirs(os.path.dirname(os.path.join(root, name)), exist_ok=True)
        os.symlink(os.path.join(src, name), os.path.join(root, name))
    for relative, text in case.files:
        path = inside(root, relative)
        with open(path, 'w', encoding='utf-8') as f:
            f.write(text)
    for line_no, step in case.make:
        what, args = step[0], step[1:]
        if what == 'directory' and len(args) == 1:
            os.makedirs(inside(root, args[0]))
        elif what == 'symlink-loop' and len(args) == 1:
            path = inside(root, args[0])
            os.symlink(os.path.basename(path) + '.loop', path)
            os.symlink(os.path.basename(path), path + '.loop')
        elif what == 'unreadable' and len(args) == 1:
            if os.geteuid() == 0:
                return 'running as root, where no file is unreadable'
            os.chmod(inside(root, args[0]), 0)
        elif what == 'big-mesh' and len(args) == 2:
            big_mesh(inside(root, args[0]), int(args[1]))
        elif what == 'nan-stl' and len(args) == 1:
            nan_stl(inside(root, args[0]))
        elif what == 'copy' and len(args) == 2:
            shutil.copyfile(os.path.join(src, args[0]), inside(root, args[1]))
        elif what == 'truncate' and len(args) == 2:
            with open(inside(root, args[0]), 'r+b') as f:
                f.truncate(int(args[1]))
        else:
            case.fail(line_no, "unknown make step '%s'" % ' '.join(step))
    return None


def snapshot(root, relative):
    path = os.path.join(root, relative)
    with open(path, 'rb') as f:
        return f.read()


def run_case(case, graspsynth, src, work):
    root = os.path.join(work, case.name)
    shutil.rmtree(root, ignore_errors=True)
    os.makedirs(root)
    skip = set_up(case, root, src)
    if skip:
        return 'skip', skip
    kept = {k: snapshot(root, k) for k in case.keep}
    args = [graspsynth] + [a.replace('{src}', src) for a in shlex.split(case.run)]
    env = dict(os.environ, GRASPSYNTH_DATA=src)
    try:
        r = subprocess.run(args, cwd=root, capture_output=True, text=True, errors='replace',
                           timeout=case.timeout, env=env)
    except subprocess.TimeoutExpired:
        return 'fail', 'no answer within %g s (a hang)' % case.timeout
    problems = []
    if r.returncode < 0:
        problems.append('killed by signal %d' % -r.returncode)
    elif r.returncode != case.exit:
        problems.append('exit %d, expected %d' % (r.returncode, case.exit))
    for fragment in case.messages:
        if fragment not in r.stderr:
            problems.append('stderr lacks: %s' % fragment)
    for fragment in case.outputs:
        if fragment not in r.stdout:
            problems.append('stdout lacks: %s' % fragment)
    for marker in ('AddressSanitizer', 'LeakSanitizer', 'runtime error:', 'ThreadSanitizer', 'terminate called'):
        if marker in r.stderr:
            problems.append('stderr reports: %s' % marker)
    if 'error' in r.stdout.lower() and case.exit == 2:
        problems.append('an error went to stdout')
    for relative in case.absent:
        if os.path.lexists(os.path.join(root, relative)):
            problems.append('%s was written' % relative)
    for relative, before in kept.items():
        if snapshot(root, relative) != before:
            problems.append('%s changed' % relative)
    if problems:
        return 'fail', '; '.join(problems) + '\n    stderr: ' + r.stderr.strip().replace('\n', '\n            ')
    return 'pass', (r.stderr.strip() or r.stdout.strip()).split('\n')[0]


def main():
    if len(sys.argv) < 4:
        sys.exit('usage: bad_input_test.py GRASPSYNTH SOURCE_DIR WORK_DIR [CASE...]')
    graspsynth, src, work = (os.path.abspath(a) for a in sys.argv[1:4])
    corpus = os.path.join(src, 'tests/data/bad')
    names = sys.argv[4:] or sorted(f[:-len('.case')] for f in os.listdir(corpus) if f.endswith('.case'))
    cases = [Case(os.path.join(corpus, n + '.case')) for n in names]
    os.makedirs(work, exist_ok=True)
    counts = {'pass': 0, 'fail': 0, 'skip': 0}
    for case in cases:
        outcome, detail = run_case(case, graspsynth, src, work)
        counts[outcome] += 1
        print('%-4s %s: %s' % (outcome.upper(), case.name, detail))
    print('%d cases: %d passed, %d failed, %d skipped' % (len(cases), counts['pass'], counts['fail'], counts['skip']))
    sys.exit(1 if counts['fail'] else 0)


if __name__ == '__main__':
    main()
