#!/usr/bin/env python3
"""A small bench killed with SIGKILL at random moments, then resumed, must give the same rows and
tables as the same bench run without interruption.

  kill_resume_test.py GRASPSYNTH WORK_DIR [--trials N] [--seed S]

First the bench runs once whole (the reference) and its wall time T is measured. Then each trial
starts the bench afresh in its own folder, kills it with SIGKILL at a moment drawn uniformly from
[0.05 T, 0.95 T] (the draws come from --seed, and are printed), resumes it with --resume until it
finishes, and compares:
  - the raw rows, as sorted sets, with the four wall-clock columns (cylcm_s, concm_s, cost_s,
    validation_s) left out: every other field must be identical, byte for byte;
  - every table CSV but table4_runtimes.csv (wall-clock times), byte for byte.
A trial whose kill came after the bench had finished counts as a failure to test anything and is
redrawn (at most three times). Then a malformed row is written into a finished bench's rows
before their last line, and --resume must refuse it with the file and line, leaving the rows as
they were. Last, a full disk (files may not grow past 40 kB) part way through: exit 1 with a
message, the rows file holds whole rows only, and --resume with room again gives the reference's
rows. Exit 0 when every trial and both checks passed.
"""
import argparse
import filecmp
import os
import random
import resource
import shutil
import signal
import subprocess
import sys
import time

BENCH = ['bench', '--quick', '--objects', 'B', '--no-handmade', '--methods', 'ga,primitives', '--scenes', '2',
         '--runs', '2', '--table1-runs', '2', '--fig9-seeds', '40', '--threads', '1']
TIMING_COLUMNS = ('cylcm_s', 'concm_s', 'cost_s', 'validation_s')


def bench(graspsynth, out, resume=False, file_size_limit=None):
    def limit():
        # A full disk, portably: files may not grow past the limit (writes fail with EFBIG once
        # SIGXFSZ is ignored, as it stays across exec).
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (file_size_limit, file_size_limit))
    return subprocess.Popen([graspsynth] + BENCH + ['--out', out] + (['--resume'] if resume else []),
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            preexec_fn=limit if file_size_limit else None)


def rows_without_timing(folder):
    with open(os.path.join(folder, 'raw-1-of-1.csv')) as f:
        lines = f.read().split('\n')
    header = lines[0].split(',')
    drop = {header.index(c) for c in TIMING_COLUMNS}
    keep = lambda line: ','.join(v for k, v in enumerate(line.split(',')) if k not in drop)
    return keep(lines[0]), sorted(keep(line) for line in lines[1:] if line)


def tables(folder):
    return sorted(f for f in os.listdir(folder) if f.endswith('.csv') and not f.startswith('raw-') and f != 'table4_runtimes.csv')


def compare(reference, folder):
    problems = []
    ref_header, ref_rows = rows_without_timing(reference)
    header, rows = rows_without_timing(folder)
    if header != ref_header:
        problems.append('raw-row header differs')
    if rows != ref_rows:
        missing = sorted(set(ref_rows) - set(rows))
        extra = sorted(set(rows) - set(ref_rows))
        problems.append('raw rows differ: %d rows, reference %d; %d missing, %d extra, %d duplicated%s' %
                        (len(rows), len(ref_rows), len(missing), len(extra), len(rows) - len(set(rows)),
                         ('; first missing: ' + missing[0][:200]) if missing else ''))
    if tables(folder) != tables(reference):
        problems.append('table files differ: %s vs %s' % (tables(folder), tables(reference)))
    for name in tables(reference):
        if os.path.exists(os.path.join(folder, name)) and not filecmp.cmp(os.path.join(reference, name), os.path.join(folder, name), shallow=False):
            problems.append('%s differs' % name)
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('graspsynth')
    parser.add_argument('work')
    parser.add_argument('--trials', type=int, default=10)
    parser.add_argument('--seed', type=int, default=20261222)
    a = parser.parse_args()
    graspsynth = os.path.abspath(a.graspsynth)
    a.work = os.path.abspath(a.work)
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    reference = os.path.join(a.work, 'reference')
    start = time.monotonic()
    p = bench(graspsynth, reference)
    _, err = p.communicate()
    whole = time.monotonic() - start
    if p.returncode != 0:
        sys.exit('the reference bench failed (exit %d): %s' % (p.returncode, err))
    print('reference bench: %.1f s, %d rows' % (whole, len(rows_without_timing(reference)[1])))

    rng = random.Random(a.seed)
    passed = 0
    for trial in range(1, a.trials + 1):
        folder = os.path.join(a.work, 'trial-%02d' % trial)
        for attempt in range(3):
            shutil.rmtree(folder, ignore_errors=True)
            at = rng.uniform(0.05, 0.95) * whole
            p = bench(graspsynth, folder)
            try:
                p.wait(timeout=at)
                killed = False
            except subprocess.TimeoutExpired:
                p.send_signal(signal.SIGKILL)
                p.wait()
                killed = True
            if killed:
                break
            print('trial %d: the bench finished before %.2f s; drawing another moment' % (trial, at))
        if not killed:
            print('FAIL trial %d: no kill landed while the bench ran' % trial)
            continue
        cut = 0
        raw = os.path.join(folder, 'raw-1-of-1.csv')
        if os.path.exists(raw):
            with open(raw, 'rb') as f:
                data = f.read()
            cut = max(0, data.count(b'\n') - 1)  # whole rows after the header
        r = bench(graspsynth, folder, resume=True)
        _, err = r.communicate()
        if r.returncode != 0:
            print('FAIL trial %d: killed at %.2f s, --resume failed (exit %d): %s' % (trial, at, r.returncode, err.strip()))
            continue
        problems = compare(reference, folder)
        if problems:
            print('FAIL trial %d: killed at %.2f s (%d rows written): %s' % (trial, at, cut, '; '.join(problems)))
        else:
            passed += 1
            print('PASS trial %d: killed at %.2f s with %d whole rows written; resumed to the same rows and tables' % (trial, at, cut))

    # A malformed row before the last one is refused by --resume with its line; the rows stay.
    broken = os.path.join(a.work, 'malformed')
    shutil.copytree(reference, broken)
    raw = os.path.join(broken, 'raw-1-of-1.csv')
    with open(raw) as f:
        lines = f.read().split('\n')
    lines[2] = lines[2][:len(lines[2]) // 2]
    with open(raw, 'w') as f:
        f.write('\n'.join(lines))
    with open(raw, 'rb') as f:
        before = f.read()
    r = bench(graspsynth, broken, resume=True)
    _, err = r.communicate()
    with open(raw, 'rb') as f:
        after = f.read()
    malformed_ok = r.returncode == 2 and (raw + ':3:') in err and before == after
    print('%s malformed row: --resume exit %d, %s; rows %s' % ('PASS' if malformed_ok else 'FAIL', r.returncode,
          err.strip().split('\n')[0] if err.strip() else 'no message', 'unchanged' if before == after else 'CHANGED'))

    # A full disk part way: exit 1 with a message, the file holds whole jobs only, and --resume
    # (with room again) finishes it to the reference's rows.
    full = os.path.join(a.work, 'full-disk')
    r = bench(graspsynth, full, file_size_limit=40000)
    _, err = r.communicate()
    raw = os.path.join(full, 'raw-1-of-1.csv')
    with open(raw, 'rb') as f:
        data = f.read()
    whole_rows = data.endswith(b'\n') and len(data) <= 40000
    r2 = bench(graspsynth, full, resume=True)
    _, err2 = r2.communicate()
    full_ok = r.returncode == 1 and 'cannot append rows to ' + raw in err and whole_rows and r2.returncode == 0 and not compare(reference, full)
    print('%s full disk: exit %d, %s; %d bytes of whole rows kept; --resume exit %d%s' % (
        'PASS' if full_ok else 'FAIL', r.returncode, err.strip().split('\n')[-1] if err.strip() else 'no message', len(data),
        r2.returncode, (', ' + '; '.join(compare(reference, full))) if r2.returncode == 0 else ': ' + err2.strip()))

    print('kill and resume: %d of %d trials passed' % (passed, a.trials))
    sys.exit(0 if passed == a.trials and malformed_ok and full_ok else 1)


if __name__ == '__main__':
    main()
