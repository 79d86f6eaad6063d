#!/usr/bin/env bash
# Training throughput on the lid task (not CI): runs PPO with the default
# config for N iterations and prints medians of steps/s and of the time per
# iteration spent in physics, inference (incl. normalization, bookkeeping)
# and the PPO update.
# Usage: benchmarks/training_throughput.sh [iterations] [build] [train options...]
set -euo pipefail
iterations=${1:-100}
build=${2:-build}
shift $(( $# < 2 ? $# : 2 ))  # the rest are train options, e.g. --set ppo.threads=1
out=$(mktemp -d)
steps=$((iterations * 4096))
"$build/apps/tac2motion" train --config configs/tac2motion_cylinder.yaml --out "$out" "$@" \
  --set ppo.total_steps=$steps --set ppo.checkpoint_every=100000 > /dev/null
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
col() { tail -n +12 "$out/metrics.csv" | cut -d, -f"$1" | median; }  # skip warm-up
sps=$(col 3); phys=$(col 12); inf=$(col 13); upd=$(col 14)
awk -v it="$iterations" -v sps="$sps" -v p="$phys" -v i="$inf" -v u="$upd" 'BEGIN {
  t = p + i + u
  printf "iterations %d (4096 steps each), medians after warm-up:\n", it
  printf "  %.0f policy steps/s including the PPO update\n", sps
  printf "  per iteration: physics %.3f s (%.0f%%), inference %.3f s (%.0f%%), update %.3f s (%.0f%%)\n", p, 100*p/t, i, 100*i/t, u, 100*u/t
  printf "  20M steps would take %.0f min\n", 20000000/sps/60
}'
rm -rf "$out"
