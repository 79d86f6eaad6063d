#!/usr/bin/env bash
# Macro benchmark (not CI): trains the full Tac2Motion reward and the
# baseline reward on the cylinder lid for the same budget, then evaluates
# both on 100 agents per shape. Usage: benchmarks/train_compare.sh [steps] [build]
set -euo pipefail
steps=${1:-10000000}
build=${2:-build}
bin=${T2M_BIN:-"$build/apps/tac2motion"}
mkdir -p runs
for variant in tac2motion baseline; do
  /usr/bin/time -v "$bin" train --config "configs/${variant}_cylinder.yaml" \
    --out "runs/${variant}_cylinder" --force --set ppo.total_steps="$steps" \
    2> "runs/${variant}_cylinder.time" | tail -n 3
done
for variant in tac2motion baseline; do
  "$bin" eval --policy "runs/${variant}_cylinder/policy.pt" --lid cylinder,square,hexagon \
    --agents 100 --config "configs/${variant}_cylinder.yaml" --csv "runs/${variant}_cylinder/eval.csv"
done
