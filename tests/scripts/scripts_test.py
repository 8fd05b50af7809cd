#!/usr/bin/env python3
"""Every script in scripts/ behaves as a command: `--help` prints what it does and exits 0; an
unknown option exits 2 with a message on stderr whose last line names the script; neither writes a
file, in the folder it runs in or in the source tree, or starts any work (each gets 60 s).

    tests/scripts/scripts_test.py SOURCE_DIR BUILD_DIR
"""
import os
import pathlib
import signal
import subprocess
import sys
import tempfile


def run(command, cwd, env):
    p = subprocess.Popen(command, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         start_new_session=True)
    try:
        out, err = p.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.communicate()
        return None, "", "timed out after 60 s: it started work"
    return p.returncode, out, err


def tree_state(source):
    """Modified and untracked files of the source tree (git), or None outside a git checkout."""
    try:
        r = subprocess.run(["git", "-C", str(source), "status", "--porcelain", "--untracked-files=all"],
                           capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return set(r.stdout.splitlines()) if r.returncode == 0 else None


def scripts(source):
    for path in sorted((source / "scripts").iterdir()):
        if path.suffix == ".sh" and path.name != "usage.sh":  # usage.sh is sourced, not run
            yield path, ["bash", str(path)]
        elif path.suffix == ".py" and path.read_text().startswith("#!"):  # the programs, not the modules
            yield path, [sys.executable, str(path)]


def main():
    source, build = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
    # No bytecode caches: a script importing its neighbours must not write into scripts/.
    env = dict(os.environ, BUILD=str(build), BUILD_DIR=str(build), GRASPSYNTH=str(build / "apps" / "graspsynth"),
               PYTHONDONTWRITEBYTECODE="1")
    before = tree_state(source)
    failures, checked = [], 0
    for path, command in scripts(source):
        name = path.name
        for args, want in ((["--help"], 0), (["--no-such-option"], 2)):
            with tempfile.TemporaryDirectory() as cwd:
                status, out, err = run(command + args, cwd, env)
                what = f"{name} {args[0]}"
                if status != want:
                    failures.append(f"{what}: exit {status}, expected {want}; stderr: {err.strip()[:300]!r}")
                elif want == 0 and not out.strip():
                    failures.append(f"{what}: printed nothing on stdout")
                elif want == 2 and (not err.strip() or name not in err.strip().splitlines()[-1]):
                    # One line naming the script (argparse's usage lines come before its line).
                    failures.append(f"{what}: expected a message naming {name} on stderr, got {err.strip()[:300]!r}")
                if os.listdir(cwd):
                    failures.append(f"{what}: wrote {sorted(os.listdir(cwd))} in the folder it ran in")
            checked += 1
    after = tree_state(source)
    if before is not None and after is not None and after - before:
        failures.append(f"the scripts changed the source tree: {sorted(after - before)}")
    for f in failures:
        print("FAIL", f)
    print(f"scripts_test: {checked} invocations of {checked // 2} scripts, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
