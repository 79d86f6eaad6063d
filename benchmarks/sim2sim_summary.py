#!/usr/bin/python3
"""Summarizes benchmarks/sim2sim.sh's episodes: one row per reality.

  sim2sim_summary.py OUT LIMIT_S NAME LID RATE EPISODE_S

Reads OUT/episodes/<reality>_<i>.hand.txt (hwsim's summary: the true lid
rotation, time running, first revolution, safety counters) and
<reality>_<i>.deploy.txt (deploy's deadline misses); writes OUT/sim2sim.csv
(atomically) and prints a Markdown table plus the fraction of realities
with SR >= 0.5. An episode whose hand or deploy never ran counts as a
failure and is listed. The watchdog trip that ends every episode (deploy
stops sending after EPISODE_S) is not counted; one before that is.
"""
import csv
import os
import re
import statistics
import sys
from collections import defaultdict


def number(pattern, text, default=None):
    m = re.search(pattern, text)
    return float(m.group(1)) if m else default


def main():
    out, limit, name, lid, rate = sys.argv[1], float(sys.argv[2]), *sys.argv[3:6]
    episode_s = float(sys.argv[6])
    folder = os.path.join(out, "episodes")
    rows = defaultdict(list)
    broken = []
    for f in sorted(os.listdir(folder)):
        if not f.endswith(".hand.txt"):
            continue
        tag = f[: -len(".hand.txt")]
        reality = tag.rsplit("_", 1)[0]
        hand = open(os.path.join(folder, f)).read()
        deploy_path = os.path.join(folder, tag + ".deploy.txt")
        deploy = open(deploy_path).read() if os.path.exists(deploy_path) else ""
        running = number(r"in ([\d.]+) s running", hand, 0.0)
        left = number(r"left running at ([\d.]+) s", hand, -1.0)
        trips = number(r"watchdog trips (\d+)", hand, 0)
        holding = "final mode holding" in hand
        if holding and trips > 0 and left >= episode_s - 0.3:
            trips -= 1  # the end of the episode, not a fault
        first = number(r"first revolution at ([\d.]+) s", hand, -1.0)
        misses = number(r"cycles, (\d+) deadline misses", deploy)
        if running <= 0 or misses is None:
            broken.append(tag)
        rows[reality].append({
            "rotation": number(r"(-?[\d.]+) rad in [\d.]+ s running", hand, 0.0),
            "running": running,
            "first": first,
            "success": 0 <= first <= limit + 1e-9,
            "rejected": number(r"rejected (\d+)", hand, 0),
            "watchdog": trips,
            "dropped": number(r"dropped by the link (\d+)", hand, 0),
            "resets": number(r"physics resets (\d+)", hand, 0),
            "misses": misses or 0,
        })
    # Episodes whose hand summary is missing entirely (hwsim crashed).
    for f in sorted(os.listdir(folder)):
        if f.endswith(".hand.log"):
            tag = f[: -len(".hand.log")]
            if not os.path.exists(os.path.join(folder, tag + ".hand.txt")):
                broken.append(tag)
                rows[tag.rsplit("_", 1)[0]].append(
                    {"rotation": 0, "running": 0, "first": -1, "success": False,
                     "rejected": 0, "watchdog": 0, "dropped": 0, "resets": 0,
                     "misses": 0})

    fields = ["controller", "lid", "rate_hz", "reality", "episodes", "rs_rad_s",
              "sr", "rt_s", "rt_n", "rejected", "watchdog_trips",
              "dropped_by_link", "deadline_misses", "physics_resets"]
    table = []
    for reality in sorted(rows):
        eps = rows[reality]
        rs = [e["rotation"] / e["running"] if e["running"] > 0 else 0 for e in eps]
        rts = [e["first"] for e in eps if e["first"] >= 0]
        table.append({
            "controller": name, "lid": lid, "rate_hz": rate, "reality": reality,
            "episodes": len(eps),
            "rs_rad_s": round(statistics.median(rs), 3),
            "sr": round(sum(e["success"] for e in eps) / len(eps), 2),
            "rt_s": round(statistics.mean(rts), 2) if rts else "",
            "rt_n": len(rts),
            "rejected": int(sum(e["rejected"] for e in eps)),
            "watchdog_trips": int(sum(e["watchdog"] for e in eps)),
            "dropped_by_link": int(sum(e["dropped"] for e in eps)),
            "deadline_misses": int(sum(e["misses"] for e in eps)),
            "physics_resets": int(sum(e["resets"] for e in eps)),
        })
    path = os.path.join(out, "sim2sim.csv")
    with open(path + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(table)
    os.replace(path + ".tmp", path)

    print(f"| reality | RS (rad/s, median) | SR | RT (s, n) | rejected | "
          f"watchdog | dropped | deadline misses |")
    print("|---|---|---|---|---|---|---|---|")
    for r in table:
        rt = f"{r['rt_s']} ({r['rt_n']})" if r["rt_n"] else f"- (0)"
        print(f"| {r['reality']} | {r['rs_rad_s']} | {r['sr']} | {rt} | "
              f"{r['rejected']} | {r['watchdog_trips']} | "
              f"{r['dropped_by_link']} | {r['deadline_misses']} |")
    passed = sum(r["sr"] >= 0.5 for r in table)
    print(f"\n{name}: SR >= 0.5 in {passed}/{len(table)} realities "
          f"({passed / max(1, len(table)):.2f}); wrote {path}")
    if broken:
        print(f"episodes that did not run (counted as failures): "
              f"{', '.join(broken)}")


if __name__ == "__main__":
    main()
