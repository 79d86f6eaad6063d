"""What the Python tests share: the built program, the source tree, and a
runner for the command line whose output the tests compare against."""

import os
import re
import subprocess

SOURCE = os.environ.get("T2M_SOURCE_DIR", os.getcwd())
PROGRAM = os.environ.get("T2M_BIN", os.path.join(SOURCE, "build/apps/tac2motion"))
CONFIG = os.path.join(SOURCE, "configs/v2/tac2motion_cylinder.yaml")
HYBRID = os.path.join(SOURCE, "models/tac2motion_hybrid_cylinder.pt")


def run_cli(*args, check=True):
    """Runs `tac2motion args...` in the source tree; returns (stdout, stderr)."""
    done = subprocess.run([PROGRAM, *args], cwd=SOURCE, capture_output=True,
                          text=True, timeout=600)
    if check and done.returncode != 0:
        raise AssertionError(f"tac2motion {' '.join(args)} failed: {done.stderr}")
    return done.stdout, done.stderr


def cli_error(*args):
    """The one-line error the command line prints for `args`."""
    _, err = run_cli(*args, check=False)
    match = re.search(r"tac2motion: error: (.*)", err)
    if not match:
        raise AssertionError(f"no error line in: {err!r}")
    return match.group(1).strip()
