#!/usr/bin/python3
"""The floor benchmark's JSON as a table (issue 34): per lid and thread
count, simulated seconds per wall second of MuJoCo alone and of the env,
their ratio, and the env step's time split into physics, soft finger,
learned encoder, tactile distances and the rest.

  floor_table.py RESULTS.json   (build/benchmarks/floor_benchmark
                                 --benchmark_repetitions=3
                                 --benchmark_out=RESULTS.json)

Medians over repetitions. Time per simulated second is the inverse of a
rate, so shares are ratios of inverses (see floor_benchmark.cc).
"""
import json
import re
import statistics
import sys
from collections import defaultdict

PARTS = ["Floor", "EnvNoVirtualTorquePooledEncoder", "EnvNoVirtualTorque",
         "Env", "Tactile"]
NAME = re.compile(r"BM_(\w+?)/(\d)/real_time/threads:(\d+)$")
SHAPES = ["cylinder", "square", "hexagon"]


def load(path):
    rates = defaultdict(list)  # (part, shape, threads) -> [sim_s_per_s]
    with open(path) as f:
        report = json.load(f)
    for bench in report["benchmarks"]:
        if bench.get("run_type") == "aggregate":
            continue
        match = NAME.match(bench["name"])
        if not match or "sim_s_per_s" not in bench:
            continue
        part, shape, threads = match.group(1), int(match.group(2)), int(match.group(3))
        rates[(part, shape, threads)].append(bench["sim_s_per_s"])
    return report.get("context", {}), {k: statistics.median(v) for k, v in rates.items()}


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: floor_table.py RESULTS.json")
    context, rate = load(sys.argv[1])
    print(f"host: {context.get('host_name', '?')}, {context.get('num_cpus', '?')} CPUs, "
          f"{context.get('date', '?')}; medians of repetitions")
    print()
    print("| lid | threads | MuJoCo floor | env as trained | env / floor "
          "| physics | soft finger | learned encoder | tactile distances | rest |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for (part, shape, threads) in sorted(k for k in rate if k[0] == "Floor"):
        try:
            floor, env = rate[("Floor", shape, threads)], rate[("Env", shape, threads)]
            no_vt = rate[("EnvNoVirtualTorque", shape, threads)]
            pooled = rate[("EnvNoVirtualTorquePooledEncoder", shape, threads)]
            tactile = rate[("Tactile", shape, threads)]
        except KeyError as missing:
            print(f"| {SHAPES[shape]} | {threads} | missing {missing} |")
            continue
        t_env = 1 / env
        physics = (1 / floor) / t_env
        soft = 1 - env / no_vt
        encoder = (1 / no_vt - 1 / pooled) / t_env
        distances = (1 / tactile) / t_env
        rest = 1 - physics - soft - encoder - distances
        cells = [f"{100 * x:.1f}%" for x in (physics, soft, encoder, distances, rest)]
        print(f"| {SHAPES[shape]} | {threads} | {floor:.1f} | {env:.1f} | "
              f"**{env / floor:.2f}** | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
