"""The finished runs of benchmarks/paper_table.sh: read from their folders
(eval*.csv, metrics.csv) and from the record kept in the repository
(benchmarks/paper_table_runs.csv, runs.csv's columns), because run folders
stay on the machine that trained them. Standard library only.
"""
import csv
import functools
import glob
import os
import statistics
import sys


@functools.lru_cache(maxsize=None)
def metrics_rows(run):
    """The run's metrics.csv rows (read once for every table), or () if it
    has none."""
    try:
        with open(os.path.join(run, "metrics.csv")) as f:
            return tuple(csv.DictReader(f))
    except OSError:
        return ()


def training_time(run):
    """(env steps, wall-clock s, steps / median steps/s): the last excludes
    pauses (a run stopped with SIGSTOP, or sharing the machine for a while)."""
    rows = metrics_rows(run)
    if not rows:
        return 0, 0.0, 0.0
    steps = int(rows[-1]["env_steps"])
    rate = statistics.median(float(r["steps_per_s"]) for r in rows)
    return steps, float(rows[-1].get("wall_s", 0) or 0), steps / rate if rate > 0 else 0.0


def read_runs(out, methods):
    """[(method, size, shape, seed, rs, rt or None, sr, steps, (wall_s, busy_s))]
    of the finished runs under OUT/<method> for each method directory."""
    runs = []
    for method in methods:
        for run in sorted(glob.glob(os.path.join(out, method, "*", "s*"))):
            if not os.path.exists(os.path.join(run, "done")):
                continue
            seed = int(os.path.basename(run)[1:])
            steps, wall, busy = training_time(run)
            for csv_name, size in (("eval.csv", "40 mm"), ("eval_r30.csv", "30 mm"),
                                   ("eval_r45.csv", "45 mm")):
                path = os.path.join(run, csv_name)
                if not os.path.exists(path):
                    continue
                with open(path) as f:
                    for r in csv.DictReader(f):
                        rt = float(r["rt_mean"]) if r["rt_mean"] else None
                        runs.append((method, size, r["shape"], seed, float(r["rs_mean"]),
                                     rt, float(r["sr_mean"]), steps, (wall, busy)))
    return runs


def run_key(run):
    """(method, shape or 'all', seed): the all-lids run evaluates three lids."""
    method, _, shape, seed = run[:4]
    return method, "all" if method == "all_lids" else shape, seed


def read_record(path):
    """The recorded runs, in read_runs' form; a malformed row stops with its line."""
    if not path or not os.path.exists(path):
        return []
    runs = []
    with open(path) as f:
        for line, r in enumerate(csv.DictReader(f), start=2):
            try:
                rt = float(r["rt"]) if r["rt"] else None
                runs.append((r["method"], r["size"], r["shape"], int(r["seed"]),
                             float(r["rs"]), rt, float(r["sr"]), int(r["env_steps"]),
                             (float(r["wall_s"]), float(r["median_rate_s"]))))
            except (KeyError, TypeError, ValueError) as e:
                sys.exit(f"paper_table.py: {path}:{line}: malformed run row ({e!r})")
    return runs


def merge(local, recorded):
    """Local runs, and the recorded ones that are not here."""
    here = {run_key(r) for r in local}
    return sorted(local + [r for r in recorded if run_key(r) not in here],
                  key=lambda r: r[:4])
