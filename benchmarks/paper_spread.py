"""The sections of benchmarks/paper_table.py's tables beyond the paper's
layout: how consistently a seed's agents succeed (per-agent spread), how a
run holds up beyond its training ranges (`eval --suite robustness`), and on
hands it never trained on, over DDS (benchmarks/sim2sim.sh's record).
Each returns Markdown lines. Standard library only.
"""
import csv
import os
import re
import statistics

from paper_runs import ROBUST_SR, stats

SHAPES = ["cylinder", "square", "hexagon"]


def _mine(runs, method, shape):
    return sorted((r for r in runs if r.method == method and r.size == "40 mm" and
                   r.shape == shape), key=lambda r: r.seed)


def spread_section(runs, methods):
    """Per method and shape: each seed's SR (the share of its agent batch
    that revolved in time), and RT's std across the agents that revolved at
    all (seeds with two or more such agents; with how many of the batch did)."""
    md = ["", "Per-agent spread (40 mm): SR of each seed's agent batch, seeds in order; RT's "
          "std across the agents that made a revolution within the episode, mean over seeds, "
          "with those agents per seed (of the batch).", "",
          "| method | " + " | ".join(f"SR per seed {s} | RT std [s] {s}" for s in SHAPES) + " |",
          "|---|" + "---|" * (2 * len(SHAPES))]
    for method, name in methods:
        cells = []
        for shape in SHAPES:
            mine = _mine(runs, method, shape)
            if not mine:
                cells += ["–", "–"]
                continue
            cells.append(" / ".join(f"{r.sr:.2f}" for r in mine))
            # A std needs two agents that revolved; one agent has none.
            std = stats([r.rt_std for r in mine if r.rt_agents and r.rt_agents >= 2])
            counts = ", ".join("?" if r.rt_agents is None else
                               f"{r.rt_agents}/{r.agents}" for r in mine)
            cells.append(("–" if std is None else f"{std[0]:.2f}") + f" ({counts})")
        if any(c != "–" for c in cells):
            md.append(f"| {name} | " + " | ".join(cells) + " |")
    return md


def robustness_section(runs, methods, hybrid_share=0.8):
    """Per method and shape: the share of the suite's bands a seed holds
    (SR >= ROBUST_SR) and its mean RS over the bands, mean ± std over seeds."""
    md = ["", f"Robustness (`eval --suite robustness`, the run's own lid; the all-lids policy: "
          f"cylinder): share of bands with SR >= {ROBUST_SR} and mean RS [rad/step] over the "
          "bands, mean ± std over seeds (seeds).", "",
          "| method | " + " | ".join(f"bands held {s} | RS {s}" for s in SHAPES) + " |",
          "|---|" + "---|" * (2 * len(SHAPES))]
    targets = []
    for method, name in methods:
        cells, shares = [], []
        for shape in SHAPES:
            mine = [r for r in _mine(runs, method, shape) if r.robust_bands]
            held = stats([r.robust_ok / r.robust_bands for r in mine])
            rs = stats([r.robust_rs for r in mine])
            cells.append("–" if held is None else
                         f"{held[0]:.2f} ± {held[1]:.2f} ({held[2]}; of {mine[0].robust_bands})")
            cells.append("–" if rs is None else f"{rs[0]:.4f} ± {rs[1]:.4f}")
            if held:
                shares.append(held[0])
        if shares:
            md.append(f"| {name} | " + " | ".join(cells) + " |")
            if method == "hybrid":
                share = statistics.mean(shares)
                targets.append(f"- Hybrid robustness: SR >= {ROBUST_SR} on {share:.0%} of the "
                               f"bands (average over shapes) against >= {hybrid_share:.0%}: " +
                               ("reached" if share >= hybrid_share else "not reached"))
    return md + ([""] + targets if targets else [])


# Method names may hold digits (tac2motion).
NAME = re.compile(r"^(?P<method>[a-z0-9_]+?)_(?P<shape>cylinder|square|hexagon|all)"
                  r"_s(?P<seed>\d+)$")


def sim2sim_section(path, deployable_share=0.7):
    """Per controller of the sim2sim record named <method>_<shape>_s<seed>
    (benchmarks/paper_table.sh names them so): realities with SR >= 0.5,
    RS over the realities, on the nominal one (the unrandomized scene) and
    on the trained one (the training physics drawn per episode: what eval
    measures in-sim). Over DDS, in rad/s."""
    if not path or not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    by_controller = {}
    for r in rows:
        m = NAME.match(r["controller"])
        if m:
            by_controller.setdefault((m["method"], m["shape"], int(m["seed"])), []).append(r)
    if not by_controller:
        return []
    md = ["", f"Transfer over DDS (benchmarks/sim2sim.sh, one seed per method and shape, "
          f"every shipped reality; record {path}): realities with SR >= 0.5, RS [rad/s] "
          "lowest–highest over the realities (all but `trained`), SR / RS on the nominal one (the unrandomized "
          "scene) and on the trained one (the training physics drawn per episode), episodes "
          "per reality.", "",
          "| run | realities with SR >= 0.5 | RS [rad/s] over realities | nominal SR / RS "
          "| trained SR / RS | episodes |", "|---|---|---|---|---|---|"]
    targets = []
    for (method, shape, seed), mine in sorted(by_controller.items()):
        # The trained reality is the training physics: it has its own column
        # and is not one of the realities the share and range are over.
        fixed = [r for r in mine if r["reality"] != "trained"] or mine
        held = sum(float(r["sr"]) >= 0.5 for r in fixed)
        rs = [float(r["rs_rad_s"]) for r in fixed]
        def sr_rs(reality):
            r = next((r for r in mine if r["reality"] == reality), None)
            return "–" if r is None else f"{float(r['sr']):.2f} / {float(r['rs_rad_s']):.2f}"
        md.append(f"| {method}/{shape}/s{seed} | {held}/{len(fixed)} | {min(rs):.2f}–{max(rs):.2f}"
                  f" | {sr_rs('nominal')} | {sr_rs('trained')} | {fixed[0]['episodes']} |")
        if method.startswith("deployable"):
            share = held / len(fixed)
            targets.append(f"- {method}/{shape}: SR >= 0.5 in {share:.0%} of the realities "
                           f"against >= {deployable_share:.0%}: " +
                           ("reached" if share >= deployable_share else "not reached"))
    return md + ([""] + targets if targets else [])


def separation_lines(t2m, base):
    """Per shape: Tac2Motion's margin over the baseline against the seed
    spread (sum of the two stds), in SR and in RS: RS still separates
    methods where both have SR 0 (the v2 task's action limit). With one
    seed on a side there is no spread to compare with.
    `t2m`, `base`: paper_table.cells() dicts."""
    md = []
    for shape in SHAPES:
        parts = []
        for metric, digits in (("sr", 2), ("rs", 4)):
            a, b = t2m.get((shape, metric)), base.get((shape, metric))
            if not (a and b):
                continue
            margin, spread = a[0] - b[0], a[1] + b[1]
            if min(a[2], b[2]) < 2:
                verdict = "one seed on a side: no spread measured"
            elif margin > spread:
                verdict = "above by more than the spread"
            elif -margin > spread:
                verdict = "below by more than the spread"
            else:
                verdict = "not separated"
            parts.append(f"{metric.upper()} {margin:+.{digits}f}, seed spread (sum of stds) "
                         f"{spread:.{digits}f} over {a[2]}/{b[2]} seeds: {verdict}")
        if parts:
            md.append(f"- {shape}: Tac2Motion − baseline " + "; ".join(parts))
    return md
