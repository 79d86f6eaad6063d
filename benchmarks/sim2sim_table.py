#!/usr/bin/python3
"""Records sim2sim runs in the repository and prints them side by side.

  sim2sim_table.py RECORD.csv [RUN/sim2sim.csv ...]

Each RUN/sim2sim.csv (benchmarks/sim2sim.sh's output) replaces the record's
rows of the same controller and reality, so a run over some realities
(T2M_REALITIES) adds to the controller's others; the record is written
atomically. Then prints
one Markdown table, a row per reality and a column per controller ("SR /
RS rad/s"), and the fraction of realities with SR >= 0.5 per controller.
"""
import csv
import os
import sys


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main():
    record, runs = sys.argv[1], sys.argv[2:]
    rows = read(record) if os.path.exists(record) else []
    fields = list(rows[0].keys()) if rows else None
    for run in runs:
        new = read(run)
        if not new:
            continue
        fields = fields or list(new[0].keys())
        keys = {(r["controller"], r["reality"]) for r in new}
        rows = [r for r in rows if (r["controller"], r["reality"]) not in keys] + new
    if not rows:
        sys.exit("sim2sim_table: nothing recorded yet")
    with open(record + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    os.replace(record + ".tmp", record)

    controllers = list(dict.fromkeys(r["controller"] for r in rows))
    realities = sorted({r["reality"] for r in rows},
                       key=lambda n: (n != "nominal", n))
    cell = {(r["controller"], r["reality"]): r for r in rows}
    print("| reality | " + " | ".join(controllers) + " |")
    print("|---" * (len(controllers) + 1) + "|")
    for reality in realities:
        line = [reality]
        for c in controllers:
            r = cell.get((c, reality))
            line.append(f"{float(r['sr']):.2f} / {float(r['rs_rad_s']):.2f}"
                        if r else "")
        print("| " + " | ".join(line) + " |")
    line = ["**SR >= 0.5 in**"]
    for c in controllers:
        mine = [r for r in rows if r["controller"] == c]
        passed = sum(float(r["sr"]) >= 0.5 for r in mine)
        line.append(f"**{passed}/{len(mine)}**")
    print("| " + " | ".join(line) + " |")
    line = ["lid, rate, episodes"]
    for c in controllers:
        r = next(r for r in rows if r["controller"] == c)
        line.append(f"{r['lid']}, {float(r['rate_hz']):.0f} Hz, {r['episodes']}")
    print("| " + " | ".join(line) + " |")


if __name__ == "__main__":
    main()
