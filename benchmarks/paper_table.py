#!/usr/bin/python3
"""Tables of benchmarks/paper_table.sh: per-seed metrics to mean ± std.

  paper_table.py OUT BUDGET HYBRID_BUDGET [RECORD]

Reads OUT/<method>/<shape>/s<seed>/eval*.csv (written by `tac2motion eval`)
and metrics.csv, and writes (atomically) into OUT:
  runs.csv          one row per run and evaluated lid: seed, RS, RT, SR,
                    steps, training wall-clock
  paper_table.csv   per method and lid: mean, std over seeds, seed count,
                    and the paper's value
  paper_table_curves.csv  every run's batch RS and episodes per iteration
                    (with the curves record's runs that are not in OUT)
  paper_table.md    the paper's layout, ours beside the paper's, the
                    all-lids policy on held-out sizes, the targets checked,
                    the wall-clock and each run's reward per step by term
RECORD (benchmarks/paper_table_runs.csv) is runs.csv kept in the repository:
run folders live on one machine, the record goes with the code. Its runs
count in the tables unless OUT holds the same run (then OUT's wins), and it
is rewritten with every run finished in OUT. Beside it, RECORD's name with
_curves keeps the finished runs' training curves (paper_curves.py).
Cells that have not finished are left out; the seed count says how many
seeds a cell has. Uses only the standard library (Debian's python3).
"""
import csv
import glob
import io
import os
import statistics
import sys

from paper_curves import curves_record_path, merged_curves
from paper_runs import (RECORD_COLUMNS, merge, metrics_rows, read_record, read_runs,
                        record_row, run_key, stats)
from paper_spread import robustness_section, separation_lines, sim2sim_section, spread_section

SHAPES = ["cylinder", "square", "hexagon"]
ALL_LIDS_NAME = "Tac2Motion, one policy for all lids"


def csv_line(*fields):
    """One CSV row, quoting fields that hold a comma (method names do)."""
    buf = io.StringIO()
    csv.writer(buf, lineterminator="").writerow(fields)
    return buf.getvalue()


METHODS = [  # directory, row name, paper's row
    ("baseline", "Baseline", "Baseline"),
    ("cpr_rr", "CPR+RR", "CPR+RR"),
    ("crr_rr", "CRR+RR", "CRR+RR"),
    ("tac2motion", "Tac2Motion", "Tac2Motion"),
    ("hybrid", "Tac2Motion + MPC warm start (hybrid)", None),
    ("curriculum", "Tac2Motion from the cylinder policy (curriculum)", None),
    ("all_lids", ALL_LIDS_NAME, None),
    # Model-based rows (benchmarks/paper_table.sh evaluates them; nothing to
    # train, so one "seed": the evaluation's).
    ("mpc", "MPC (model-based: Ipopt plan + tracking)", None),
    ("sampling", "Predictive-sampling MPC (model-based)", None),
]
# RS is the paper's rot_score where measured (older records: unclamped),
# "rad/s" the unclamped speed; the paper gives no rad/s.
METRICS = ["rs", "rad/s", "rt", "sr"]
PAPER_METRICS = ["rs", "rt", "sr"]


def write_atomically(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def paper_values():
    here = os.path.dirname(os.path.abspath(__file__))
    table = {}
    with open(os.path.join(here, "paper_results.csv")) as f:
        for r in csv.DictReader(f):
            table[(r["method"], r["shape"])] = {m: float(r[m]) for m in PAPER_METRICS}
    return table


def cells(runs, method, size):
    """{(shape, metric): stats} including shape 'avg' (per-seed averages)."""
    mine = [r for r in runs if r.method == method and r.size == size]
    result = {}
    by_seed = {}
    for r in mine:
        by_seed.setdefault(r.seed, {})[r.shape] = {
            "rs": r.rot_score if r.rot_score is not None else r.rs,
            "rad/s": r.rs_per_s, "rt": r.rt, "sr": r.sr}
    for metric in METRICS:
        for shape in SHAPES:
            s = stats([v[shape][metric] for v in by_seed.values() if shape in v])
            if s:
                result[(shape, metric)] = s
        # The average over shapes, per seed that has all three.
        full = [v for v in by_seed.values() if all(s in v for s in SHAPES)]
        per_seed = []
        for v in full:
            vals = [v[s][metric] for s in SHAPES]
            per_seed.append(None if None in vals else statistics.mean(vals))
        s = stats(per_seed)
        if s:
            result[("avg", metric)] = s
    return result


def fmt(s, metric):
    if s is None:
        return "–"
    digits = 4 if metric == "rs" else 2
    mean, std, n = s
    return f"{mean:.{digits}f} ± {std:.{digits}f} ({n})"


# Weighted reward terms per step in metrics.csv, as the README names them.
REWARD_TERMS = [("mean_reward", "reward/step"), ("r_cpr", "λ_cpr·ΣG"),
                ("r_crr", "λ_crr·releases"), ("r_rr", "rotation"), ("r_gaiting", "gaiting"),
                ("r_baseline_twist", "baseline twist"),
                ("r_baseline_distance", "baseline tip distance"), ("rs", "batch RS")]


def reward_terms(run, last=10):
    """Each term's mean over the run's last `last` iterations, and the steps
    reached: what a policy is paid for where training ended."""
    rows = metrics_rows(run)[-last:]
    if not rows:
        return None, 0
    means = [statistics.mean(float(r.get(c) or 0) for r in rows) for c, _ in REWARD_TERMS]
    return means, int(rows[-1]["env_steps"])


def main():
    if len(sys.argv) not in (4, 5, 6):
        sys.exit("usage: paper_table.py OUT BUDGET HYBRID_BUDGET [RECORD [SIM2SIM_RECORD]]")
    out, budget, hybrid_budget = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    record = sys.argv[4] if len(sys.argv) >= 5 else None
    sim2sim_record = sys.argv[5] if len(sys.argv) == 6 else None
    eval_steps = os.environ.get("T2M_EVAL_STEPS", "600")
    if not os.path.isdir(out):
        sys.exit(f"paper_table.py: no run folder {out} (benchmarks/paper_table.sh makes it)")
    local = read_runs(out, [m for m, _, _ in METHODS])
    runs = merge(local, read_record(record))
    # Read (and check) every input before anything is written.
    draw, kept = merged_curves(out, [m for m, _, _ in METHODS],
                               record and curves_record_path(record))
    from_record = {run_key(r) for r in runs} - {run_key(r) for r in local}
    paper = paper_values()
    lids = SHAPES + ["avg"]

    csv_rows = ["method,size,shape,metric,mean,std,seeds,paper"]
    md = [f"Per-shape training: {budget:,} steps per run from scratch; hybrid "
          f"{hybrid_budget:,} steps after behaviour cloning the best 8 of 32 MPC episodes; "
          f"100 agents x {eval_steps} steps per evaluation (model-based rows: the agents "
          "of their eval.csv), training randomization. "
          "Cells: mean ± std over seeds (seeds).", ""]
    header = ("| method | " + " | ".join(f"{m.upper()} {l}" for m in METRICS for l in lids) +
              " |")
    md += [header, "|" + "---|" * (1 + len(METRICS) * len(lids))]
    for method, name, paper_name in METHODS:
        c = cells(runs, method, "40 mm")
        if c:
            md.append(f"| {name} | " + " | ".join(
                fmt(c.get((l, m)), m) for m in METRICS for l in lids) + " |")
        if paper_name:
            md.append(f"| {paper_name} (paper) | " + " | ".join(
                f"{paper[(paper_name, l)][m]:.{4 if m == 'rs' else 2}f}"
                if m in paper[(paper_name, l)] else "–" for m in METRICS
                for l in lids) + " |")
        for (shape, metric), (mean, std, n) in sorted(c.items()):
            p = paper.get((paper_name, shape), {}).get(metric, "") if paper_name else ""
            csv_rows.append(csv_line(name, "40 mm", shape, metric, f"{mean:.6g}",
                                     f"{std:.6g}", n, p))

    # The all-lids policy on sizes it did not train on.
    held_out = [(size, cells(runs, "all_lids", size)) for size in ("30 mm", "45 mm")]
    if any(c for _, c in held_out):
        md += ["", "All-lids policy on lid sizes outside its training range:", "",
               "| size | " + " | ".join(f"{m.upper()} {l}" for m in METRICS for l in lids) + " |",
               "|" + "---|" * (1 + len(METRICS) * len(lids))]
        for size, c in held_out:
            md.append(f"| {size} | " + " | ".join(
                fmt(c.get((l, m)), m) for m in METRICS for l in lids) + " |")
            for (shape, metric), (mean, std, n) in sorted(c.items()):
                csv_rows.append(csv_line(ALL_LIDS_NAME, size, shape, metric,
                                         f"{mean:.6g}", f"{std:.6g}", n, ""))

    # The targets, as measured.
    md += ["", "Targets:", ""]
    t2m, base = cells(runs, "tac2motion", "40 mm"), cells(runs, "baseline", "40 mm")
    for label, c, target in (("Tac2Motion per shape", t2m, 0.74),
                             ("Hybrid", cells(runs, "hybrid", "40 mm"), 0.85),
                             ("All-lids policy", cells(runs, "all_lids", "40 mm"), 0.74)):
        s = c.get(("avg", "sr"))
        md.append(f"- {label}: SR avg {fmt(s, 'sr')} against >= {target}: " +
                  ("not measured yet" if s is None else
                   "reached" if s[0] >= target else "not reached"))
    md += separation_lines(t2m, base)

    named = [(m, n) for m, n, _ in METHODS]
    md += spread_section(runs, named)
    md += robustness_section(runs, named)
    md += sim2sim_section(sim2sim_record)

    # Wall-clock per run and in total.
    run_rows = [",".join(RECORD_COLUMNS)]
    walls, scores = {}, {}
    for r in runs:
        run_rows.append(csv_line(*record_row(r)))
        if r.steps == 0:  # a model-based row: nothing trained
            continue
        key = run_key(r)
        walls[key] = (r.steps, r.wall)
        if r.size == "40 mm":  # the all-lids run: its three shapes, averaged
            scores.setdefault(key, []).append((r.rs, r.rt, r.sr))
    demo_wall = 0.0
    for path in glob.glob(os.path.join(out, "demos", "*", "wall_s")):
        with open(path) as f:
            demo_wall += float(f.read())
    wall_total = sum(w[0] for _, w in walls.values())
    busy_total = sum(w[1] for _, w in walls.values())
    md += ["", f"Wall-clock: {len(walls)} finished runs, training {wall_total / 3600:.2f} h "
           f"({busy_total / 3600:.2f} h at each run's median rate, without pauses), "
           f"MPC demos {demo_wall / 60:.1f} min, total {(wall_total + demo_wall) / 3600:.2f} h "
           "(evaluation not counted)" +
           (f"; {len(from_record)} runs from the record {record} (marked *: their folders "
            "are not on this machine, so no reward breakdown)" if from_record else "") + ".", "",
           "| run | RS | RT [s] | SR | steps | training wall-clock | at the median rate | "
           "median steps/s |",
           "|---|---|---|---|---|---|---|---|"]
    for key, (steps, (wall, busy)) in sorted(walls.items()):
        method, shape, seed = key
        rate = f"{steps / busy:,.0f}" if busy > 0 else "–"
        per_lid = scores.get(key, [])
        rts = [rt for _, rt, _ in per_lid if rt is not None]
        rs = f"{statistics.mean(r for r, _, _ in per_lid):.4f}" if per_lid else "–"
        rt = f"{statistics.mean(rts):.2f}" if rts else "–"
        sr = f"{statistics.mean(x for _, _, x in per_lid):.2f}" if per_lid else "–"
        mark = "*" if key in from_record else ""
        md.append(f"| {method}/{shape}/s{seed}{mark} | {rs} | {rt} | {sr} | {steps:,} | "
                  f"{wall / 60:.1f} min | {busy / 60:.1f} min | {rate} |")

    # Why a run turns the lid or not: what it is paid for at the end.
    md += ["", "Reward per step by term (weighted, mean of each run's last 10 iterations):",
           "", "| run | " + " | ".join(label for _, label in REWARD_TERMS) + " |",
           "|---|" + "---|" * len(REWARD_TERMS)]
    for method, shape, seed in sorted(walls):
        means, steps = reward_terms(os.path.join(out, method, shape, f"s{seed}"))
        if means is None:
            continue
        md.append(f"| {method}/{shape}/s{seed} ({steps / 1e6:.1f}M) | " + " | ".join(
            f"{v:.4f}" if c == "rs" else f"{v:.3f}" if c == "r_crr" else f"{v:.2f}"
            for v, (c, _) in zip(means, REWARD_TERMS)) + " |")

    write_atomically(os.path.join(out, "runs.csv"), "\n".join(run_rows) + "\n")
    if record:
        write_atomically(record, "\n".join(run_rows) + "\n")
    write_atomically(os.path.join(out, "paper_table_curves.csv"), draw)
    if kept is not None:
        write_atomically(curves_record_path(record), kept)
    write_atomically(os.path.join(out, "paper_table.csv"), "\n".join(csv_rows) + "\n")
    write_atomically(os.path.join(out, "paper_table.md"), "\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    main()
