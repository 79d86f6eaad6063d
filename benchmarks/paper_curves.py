"""Training curves of benchmarks/paper_table.sh's runs, and their record.

Run folders are lost with the machine that trained them, and so were their
curves: the runs record kept a run's figures, not its learning curve. The
curves record (the runs record's name with `_curves`, e.g.
benchmarks/paper_table_v2_runs_curves.csv) keeps every finished run's batch
RS per iteration in the repository, so the notebook can draw a lost run's
curve beside the new seeds. Standard library only.
"""
import csv
import glob
import os
import sys

from paper_runs import metrics_rows

COLUMNS = ["method", "shape", "seed", "finished", "env_steps", "wall_s", "rs",
           "episodes_done", "episodes_revolved"]
# The kind of each column, to reject a damaged row before it is drawn.
_KINDS = [str, str, int, int, int, float, float, int, int]


def curves_record_path(record):
    """benchmarks/x_runs.csv -> benchmarks/x_runs_curves.csv."""
    root, ext = os.path.splitext(record)
    return root + "_curves" + (ext or ".csv")


def local_curves(out, methods):
    """{(method, shape, seed): [row]} of the runs under OUT (finished or
    not, row[3]); a row is COLUMNS' fields as strings."""
    result = {}
    for method in methods:
        for run in sorted(glob.glob(os.path.join(out, method, "*", "s*"))):
            metrics = metrics_rows(run)  # none for a run's s<seed>.log
            if not metrics:
                continue
            shape, seed = os.path.basename(os.path.dirname(run)), int(os.path.basename(run)[1:])
            finished = int(os.path.exists(os.path.join(run, "done")))
            result[(method, shape, seed)] = [
                [method, shape, str(seed), str(finished), r["env_steps"],
                 r.get("wall_s", "") or "", r["rs"], r["episodes_done"], r["episodes_revolved"]]
                for r in metrics]
    return result


def _check(row):
    for value, kind in zip(row, _KINDS):
        if kind is float and value == "":
            continue  # wall_s: older metrics.csv have none
        kind(value)


def read_curves_record(path):
    """{(method, shape, seed): [row]} of the record; a malformed row stops
    with its file and line."""
    if not path or not os.path.exists(path):
        return {}
    result = {}
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header != COLUMNS:
            sys.exit(f"paper_table.py: {path}:1: not a curves record (columns {header})")
        for line, row in enumerate(reader, start=2):
            try:
                if len(row) != len(COLUMNS):
                    raise ValueError(f"{len(row)} fields, not {len(COLUMNS)}")
                _check(row)
            except ValueError as e:
                sys.exit(f"paper_table.py: {path}:{line}: malformed curve row ({e})")
            result.setdefault((row[0], row[1], int(row[2])), []).append(row)
    return result


def _text(curves):
    lines = [",".join(COLUMNS)]
    for key in sorted(curves):
        lines += [",".join(row) for row in curves[key]]
    return "\n".join(lines) + "\n"


def merged_curves(out, methods, record_path):
    """(the curves to draw, the curves record's new content or None).

    To draw: every run under OUT, and the recorded ones that are not here.
    The record: the finished runs under OUT replace theirs; an unfinished
    one does not enter it (its curve would go stale)."""
    local = local_curves(out, methods)
    recorded = read_curves_record(record_path)
    draw = dict(local)
    draw.update({key: rows for key, rows in recorded.items() if key not in local})
    if not record_path:
        return _text(draw), None
    kept = dict(recorded)
    kept.update({key: rows for key, rows in local.items() if rows[0][3] == "1"})
    return _text(draw), _text(kept)
