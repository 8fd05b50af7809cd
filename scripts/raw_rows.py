"""The raw-row files of bench directories, plain or xz-compressed (the committed full run's are
xz), shared by the scripts that read them."""
import csv
import glob
import lzma


def raw_files(dirs):
    return [f for d in dirs for f in sorted(glob.glob(f"{d}/raw-*-of-*.csv") + glob.glob(f"{d}/raw-*-of-*.csv.xz"))]


def open_text(path):
    path = str(path)
    return lzma.open(path, "rt") if path.endswith(".xz") else open(path)


def read_rows(path):
    """The rows of a CSV (raw rows or a table), its '#' context lines skipped."""
    with open_text(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))
