#!/usr/bin/env bash
# What model-based demonstrations buy PPO on each lid (issues 16, 35): per
# shape, demos from `gait --controller mpc` (or sampling), then PPO from scratch and warm-started from
# them (BC + a decaying BC term), same seed and budget, in that shape's
# Tac2Motion config. Prints the steps each run needs to reach batch RS
# thresholds and a batch success rate of 0.5 and 0.9. Resumable: a finished run is
# kept, an interrupted one continues with --resume.
#   benchmarks/mpc_warm_start.sh [steps] [build-dir] [out-dir] [shapes]
set -euo pipefail
steps=${1:-400000}
build=${2:-build}
# The demo source: mpc (default) or sampling (T2M_PLANNER_SET: its
# --planner-set line); T2M_SKIP_SCRATCH=1 trains the warm-started runs only.
demo_controller=${T2M_DEMO_CONTROLLER:-mpc}
out=${3:-runs/${demo_controller}_warm_start}
shapes=${4:-cylinder square hexagon}
bin=${T2M_BIN:-$build/apps/tac2motion}
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores"
train() {  # name, extra args...
  local dir=$1; shift
  if [ -f "$dir/policy.pt" ]; then return; fi
  local resume=()
  [ -f "$dir/checkpoint.pt" ] && resume=(--resume)
  "$bin" train --config "$config" --out "$dir" "${resume[@]}" \
    --set ppo.total_steps="$steps" "$@" | tail -n 1
}
read -r -a planner <<<"${T2M_PLANNER_SET:-}"
planner_args=()
for p in "${planner[@]}"; do planner_args+=(--planner-set "$p"); done
echo "demos: $demo_controller ${T2M_PLANNER_SET:-}"
for shape in $shapes; do
  config=configs/tac2motion_${shape}.yaml
  mkdir -p "$out/$shape"
  [ -f "$out/$shape/demos/demos.csv" ] ||
    "$bin" gait --config "$config" --lid "$shape" --controller "$demo_controller" \
      "${planner_args[@]}" --out "$out/$shape/demos" --episodes 8 |
      grep -E "$demo_controller:|tracked"
  [[ "${T2M_SKIP_SCRATCH:-0}" == 1 ]] || train "$out/$shape/scratch"
  train "$out/$shape/warm" --warm-start "$out/$shape/demos" --set ppo.bc_weight=0.5
done
/usr/bin/python3 - "$out" $shapes <<'PY'
import csv, os, sys
out, shapes = sys.argv[1], sys.argv[2:]
for shape in shapes:
    for name in ("scratch", "warm"):
        if not os.path.exists(f"{out}/{shape}/{name}/metrics.csv"): continue
        rows = list(csv.DictReader(open(f"{out}/{shape}/{name}/metrics.csv")))
        def first(pred):
            for r in rows:
                if pred(r): return int(r["env_steps"])
            return None
        sr = lambda r: float(r["episodes_revolved"]) / max(1.0, float(r["episodes_done"]))
        print(f"{shape} {name}: RS>=0.005 at {first(lambda r: float(r['rs']) >= 0.005)}, "
              f"RS>=0.01 at {first(lambda r: float(r['rs']) >= 0.01)}, "
              f"RS>=0.02 at {first(lambda r: float(r['rs']) >= 0.02)}, "
              f"success>=0.5 at {first(lambda r: float(r['episodes_done']) > 0 and sr(r) >= 0.5)}, "
              f"success>=0.9 at {first(lambda r: float(r['episodes_done']) > 0 and sr(r) >= 0.9)}, "
              f"wall {float(rows[-1]['wall_s']):.0f} s, "
              f"final RS {float(rows[-1]['rs']):.4f} at {rows[-1]['env_steps']} steps")
PY
