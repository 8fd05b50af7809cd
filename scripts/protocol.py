"""The benchmark protocol (configs/protocol.yaml, the paper's; configs/golden.yaml, the golden
slice of the regression) and the parameters (configs/paper.yaml, or a bench's bench.yaml), read from
their files by the scripts that would otherwise retype their counts. Needs PyYAML (python3-yaml)."""
import glob
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent  # the repository root
PROTOCOL = ROOT / "configs" / "protocol.yaml"
PAPER_PARAMS = ROOT / "configs" / "paper.yaml"
SCHEMA = "graspsynth.protocol/1"
# Every key of a protocol file (graspsynth bench --protocol requires them all).
REQUIRED = [("schema",), ("hands",), ("objects",), ("table1", "methods"), ("table2", "handmade"),
            ("table2", "generated"), ("table2", "methods"), ("fig9", "seeds"), ("fig8", "grasps"), ("splits",)]


def _load(path):
    try:
        with open(path) as f:
            return yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        sys.exit(f"{path}: {e}")


def load_protocol(path=PROTOCOL):
    """The protocol file at path as a dict; exits with a message naming the file when it is not
    one (wrong schema, a key missing). Object letters and hand-made scene ids are strings."""
    p = _load(path)
    if not isinstance(p, dict) or p.get("schema") != SCHEMA:
        sys.exit(f"{path}: not a protocol file (schema: {SCHEMA} expected)")
    for keys in REQUIRED:
        node = p
        for k in keys:
            if not isinstance(node, dict) or k not in node:
                sys.exit(f"{path}: no {'.'.join(keys)}")
            node = node[k]
    p["objects"] = [str(o) for o in p["objects"]]
    for scene in p["table2"]["handmade"]:
        scene["id"] = str(scene["id"])
        scene["object"] = str(scene["object"])
    return p


def _flatten(node, prefix=""):
    out = {}
    for k, v in node.items():
        if isinstance(v, dict):
            out.update(_flatten(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


def load_params(path=PAPER_PARAMS):
    """A parameter file (nested, as configs/paper.yaml) as a flat dict: "ga.population" -> 160."""
    return _flatten(_load(path) or {})


def bench_params(tables_dir):
    """The parameters the bench of a tables directory ran with: the `params:` block of
    DIR/bench/bench.yaml (one shard) or of the first DIR/bench/*/bench.yaml (the shards of one
    bench share it), else configs/paper.yaml's."""
    bench = Path(tables_dir) / "bench"
    for path in sorted(glob.glob(str(bench / "bench.yaml"))) + sorted(glob.glob(str(bench / "*" / "bench.yaml"))):
        params = (_load(path) or {}).get("params")
        if isinstance(params, dict):
            return params
    return load_params()
