"""The raw-row files of bench directories, plain or xz-compressed (the committed full run's are
xz), shared by the scripts that read them."""
import csv
import glob
import lzma
import math
import os
import sys


def mean_se(values):
    """The mean of per-unit values (a run's or a scene's rate: the unit of every interval) and its
    standard error over the units; nan for the mean with no units, for the SE with fewer than two."""
    n = len(values)
    if n == 0:
        return float("nan"), float("nan")
    mean = sum(values) / n
    se = math.sqrt(sum((x - mean) ** 2 for x in values) / (n - 1) / n) if n > 1 else float("nan")
    return mean, se


def usage_error(message):
    """One line on stderr naming the script, and exit status 2 (bad input)."""
    name = os.path.basename(sys.argv[0])
    print(f"{name}: {message} ({name} --help says more)", file=sys.stderr)
    sys.exit(2)


def raw_files(dirs):
    """The raw-row files (plain or xz) of bench directories; exits with a message for a directory
    that does not exist."""
    for d in dirs:
        if d.startswith("-"):
            usage_error(f"unknown option '{d}'")
        if not os.path.isdir(d):
            usage_error(f"{d}: no such directory (expected a bench's output folder with raw-K-of-N.csv)")
    return [f for d in dirs for f in sorted(glob.glob(f"{d}/raw-*-of-*.csv") + glob.glob(f"{d}/raw-*-of-*.csv.xz"))]


def open_text(path):
    path = str(path)
    return lzma.open(path, "rt") if path.endswith(".xz") else open(path)


def read_rows(path):
    """The rows of a CSV (raw rows or a table), its '#' context lines skipped."""
    with open_text(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def complete_rows(dirs):
    """The raw rows of complete jobs, each job once, as graspsynth tables reads them: a last line
    without its newline (cut off by a kill) is dropped, and a job whose rows are not all there
    (rows_in_run) is left out. Each row says its file's version in '_version' (1: the first 20
    columns only; 2: with the split and the diagnostics; 3: with the controller's path of valid grasps)."""
    rows, seen = [], set()
    for path in raw_files(dirs):
        with open_text(path) as f:
            text = f.read()
        lines = text.split("\n")
        if not text.endswith("\n"):
            lines = lines[:-1]
        got = list(csv.DictReader([line for line in lines if line]))
        version = 3 if got and "path" in got[0] else 2 if got and "hull_share" in got[0] else 1

        def key(r):
            return (r["hand"], r["experiment"], r["scene"], r["method"], int(r["run"]))

        count = {}
        for r in got:
            count[key(r)] = count.get(key(r), 0) + 1
        here = set()
        for r in got:
            k = key(r)
            if count[k] != int(r["rows_in_run"]) or k in seen:
                continue
            here.add(k)
            r["_version"] = version
            rows.append(r)
        seen |= here
    return rows
