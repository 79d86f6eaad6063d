#!/usr/bin/env bash
# The full comparison at one budget (not CI): trains PPO with the baseline,
# CPR+RR, CRR+RR and Tac2Motion rewards from scratch and Tac2Motion
# warm-started from the gait demos, all on the cylinder with the same seed
# and steps, then runs `tac2motion compare` over them and the model-based
# gait controller (100 agents per shape).
#   benchmarks/compare_all.sh [steps] [build-dir] [out-dir]
set -euo pipefail
steps=${1:-1500000}
build=${2:-build}
out=${3:-runs/compare_all}
bin=${T2M_BIN:-$build/apps/tac2motion}
mkdir -p "$out"
[ -f "$out/demos/demos.csv" ] || "$bin" gait --config configs/tac2motion_cylinder.yaml \
  --lid cylinder --out "$out/demos" --episodes 8
for variant in baseline cpr_rr crr_rr tac2motion; do
  [ -f "$out/$variant/policy.pt" ] || "$bin" train --config "configs/${variant}_cylinder.yaml" \
    --out "$out/$variant" --set ppo.total_steps="$steps" | tail -n 1
done
[ -f "$out/tac2motion_warm/policy.pt" ] || "$bin" train --config configs/tac2motion_cylinder.yaml \
  --out "$out/tac2motion_warm" --warm-start "$out/demos" --set ppo.bc_weight=0.5 \
  --set ppo.total_steps="$steps" | tail -n 1
"$bin" compare --config configs/tac2motion_cylinder.yaml --lid cylinder,square,hexagon \
  --agents 100 --out "$out" \
  --method "Gait (model-based)=gait" \
  --method "MPC (closed loop)=mpc" \
  --method "Baseline=$out/baseline/policy.pt" \
  --method "CPR+RR=$out/cpr_rr/policy.pt" \
  --method "CRR+RR=$out/crr_rr/policy.pt" \
  --method "Tac2Motion=$out/tac2motion/policy.pt" \
  --method "Tac2Motion + gait warm start=$out/tac2motion_warm/policy.pt"
