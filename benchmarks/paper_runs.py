"""The finished runs of benchmarks/paper_table.sh: read from their folders
(eval*.csv, robustness.csv, metrics.csv) and from the record kept in the
repository (benchmarks/paper_table_runs.csv, runs.csv's columns), because
run folders stay on the machine that trained them. Standard library only.
"""
import collections
import csv
import functools
import glob
import os
import statistics
import sys

# One run evaluated on one lid. wall: (wall-clock s, s at the median rate).
# The per-agent spread (rt_std across the agents that revolved, rt_agents of
# agents) and the robustness suite (bands with SR >= 0.5 of robust_bands,
# mean RS over them) are None where not measured (older records, other lids).
# rot_score is the paper's RS (each step's change clamped to ±0.02 rad; rs is
# unclamped, rad/step) and rs_per_s the unclamped rad/s: None in records
# made before they were measured.
Run = collections.namedtuple(
    "Run", "method size shape seed rs rt sr steps wall rt_std rt_agents agents "
    "robust_bands robust_ok robust_rs rot_score rs_per_s", defaults=(None,) * 8)

# The record's columns: the first ten are the v1 record's, the rest optional.
RECORD_COLUMNS = ["method", "size", "shape", "seed", "rs", "rt", "sr", "env_steps", "wall_s",
                  "median_rate_s", "rt_std", "rt_agents", "agents", "robust_bands",
                  "robust_ok", "robust_rs", "rot_score", "rs_per_s"]
ROBUST_SR = 0.5  # a band is held when its SR reaches this (the bar)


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


def robustness(run):
    """{shape: (bands, bands with SR >= ROBUST_SR, mean RS)} of the run's
    robustness.csv (`eval --suite`), or {} without one."""
    try:
        with open(os.path.join(run, "robustness.csv")) as f:
            rows = list(csv.DictReader(f))
    except OSError:
        return {}
    result = {}
    for shape in {r["shape"] for r in rows}:
        mine = [r for r in rows if r["shape"] == shape]
        result[shape] = (len(mine), sum(float(r["sr"]) >= ROBUST_SR for r in mine),
                         statistics.mean(float(r["rs"]) for r in mine))
    return result


def read_runs(out, methods):
    """[Run] of the finished runs under OUT/<method> for each method directory."""
    runs = []
    for method in methods:
        for run in sorted(glob.glob(os.path.join(out, method, "*", "s*"))):
            if not os.path.exists(os.path.join(run, "done")):
                continue
            seed = int(os.path.basename(run)[1:])
            steps, wall, busy = training_time(run)
            suite = robustness(run)
            for csv_name, size in (("eval.csv", "40 mm"), ("eval_r30.csv", "30 mm"),
                                   ("eval_r45.csv", "45 mm")):
                path = os.path.join(run, csv_name)
                if not os.path.exists(path):
                    continue
                with open(path) as f:
                    for r in csv.DictReader(f):
                        rt = float(r["rt_mean"]) if r["rt_mean"] else None
                        robust = suite.get(r["shape"]) if size == "40 mm" else None
                        runs.append(Run(method, size, r["shape"], seed, float(r["rs_mean"]),
                                        rt, float(r["sr_mean"]), steps, (wall, busy),
                                        float(r["rt_std"]) if rt is not None else None,
                                        int(r["rt_count"]), int(r["agents"]),
                                        *(robust or (None, None, None)),
                                        _optional(r, "rot_score_mean", float),
                                        _optional(r, "rs_per_s", float)))
    return runs


def run_key(run):
    """(method, shape or 'all', seed): the all-lids run evaluates three lids."""
    return run.method, "all" if run.method == "all_lids" else run.shape, run.seed


def _optional(r, key, kind):
    return kind(r[key]) if r.get(key) not in (None, "") else None


def read_record(path):
    """The recorded runs as [Run]; a malformed row stops with its line."""
    if not path or not os.path.exists(path):
        return []
    runs = []
    with open(path) as f:
        for line, r in enumerate(csv.DictReader(f), start=2):
            try:
                runs.append(Run(
                    r["method"], r["size"], r["shape"], int(r["seed"]), float(r["rs"]),
                    _optional(r, "rt", float), float(r["sr"]), int(r["env_steps"]),
                    (float(r["wall_s"]), float(r["median_rate_s"])),
                    _optional(r, "rt_std", float), _optional(r, "rt_agents", int),
                    _optional(r, "agents", int), _optional(r, "robust_bands", int),
                    _optional(r, "robust_ok", int), _optional(r, "robust_rs", float),
                    _optional(r, "rot_score", float), _optional(r, "rs_per_s", float)))
            except (KeyError, TypeError, ValueError) as e:
                sys.exit(f"paper_table.py: {path}:{line}: malformed run row ({e!r})")
    return runs


def record_row(run):
    """The run as the record's fields (RECORD_COLUMNS)."""
    def opt(v, spec):
        return "" if v is None else format(v, spec)
    return [run.method, run.size, run.shape, run.seed, f"{run.rs:.6g}", opt(run.rt, ".4g"),
            f"{run.sr:.4g}", run.steps, f"{run.wall[0]:.0f}", f"{run.wall[1]:.0f}",
            opt(run.rt_std, ".4g"), opt(run.rt_agents, "d"), opt(run.agents, "d"),
            opt(run.robust_bands, "d"), opt(run.robust_ok, "d"), opt(run.robust_rs, ".6g"),
            opt(run.rot_score, ".6g"), opt(run.rs_per_s, ".6g")]


def stats(values):
    """(mean, std over seeds or 0 for one seed, n), or None for no value."""
    values = [v for v in values if v is not None]
    if not values:
        return None
    std = statistics.stdev(values) if len(values) > 1 else 0.0
    return statistics.mean(values), std, len(values)


def merge(local, recorded):
    """Local runs, and the recorded ones that are not here."""
    here = {run_key(r) for r in local}
    return sorted(local + [r for r in recorded if run_key(r) not in here],
                  key=lambda r: (r.method, r.size, r.shape, r.seed))
