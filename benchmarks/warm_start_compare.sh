#!/usr/bin/env bash
# What the gait warm start buys: PPO on the cylinder from scratch vs.
# warm-started from gait demos (BC + a decaying BC term), same seed and
# budget; prints the steps each needs to reach a batch success rate (share of
# finished episodes with a full revolution) and RS threshold.
#   benchmarks/warm_start_compare.sh [steps] [build-dir] [out-dir]
set -euo pipefail
steps=${1:-1500000}
build=${2:-build}
out=${3:-runs/warm_start}
bin=${T2M_BIN:-$build/apps/tac2motion}
config=configs/tac2motion_cylinder.yaml
mkdir -p "$out"
[ -f "$out/demos/demos.csv" ] || "$bin" gait --config "$config" --lid cylinder --out "$out/demos" --episodes 8
"$bin" train --config "$config" --out "$out/scratch" --force --set ppo.total_steps="$steps" | tail -n 1
"$bin" train --config "$config" --out "$out/warm" --force --warm-start "$out/demos" \
  --set ppo.total_steps="$steps" --set ppo.bc_weight=0.5 | tail -n 3
/usr/bin/python3 - "$out" <<'PY'
import csv, sys
out = sys.argv[1]
for name in ("scratch", "warm"):
    rows = list(csv.DictReader(open(f"{out}/{name}/metrics.csv")))
    def first(pred):
        for r in rows:
            if pred(r): return int(r["env_steps"])
        return None
    sr = lambda r: float(r["episodes_revolved"]) / max(1.0, float(r["episodes_done"]))
    print(f"{name}: RS>=0.02 at {first(lambda r: float(r['rs']) >= 0.02)} steps, "
          f"RS>=0.04 at {first(lambda r: float(r['rs']) >= 0.04)}, "
          f"success>=0.5 at {first(lambda r: float(r['episodes_done']) > 0 and sr(r) >= 0.5)}, "
          f"final RS {float(rows[-1]['rs']):.4f}")
PY
