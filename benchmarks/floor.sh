#!/usr/bin/env bash
# The MuJoCo floor against the env (issue 34), as a table: simulated seconds
# per wall second on 1 and 2 threads and the env step's time by part.
#   benchmarks/floor.sh [POLICY_PATTERN] [REPS] [BUILD]
# POLICY_PATTERN: a policy path with {shape} for the lid (default the
# committed v1 hybrid policies; the v2 ones, 10 Hz:
# models/v2/tac2motion_hybrid_{shape}.pt). Writes runs/floor/<name>.json.
set -euo pipefail
cd "$(dirname "$0")/.."
default_pattern='models/tac2motion_hybrid_{shape}.pt'  # braces: not in ${:-}
pattern=${1:-$default_pattern}
reps=${2:-3}
build=${3:-build}
bin=$build/benchmarks/floor_benchmark
[ -x "$bin" ] || { echo "floor.sh: no $bin (build first)" >&2; exit 2; }
mkdir -p runs/floor
name=$(basename "$(dirname "$pattern")")_$(basename "$pattern" .pt | tr -d '{}')
out=runs/floor/$name.json
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; $pattern, $reps repetitions"
T2M_FLOOR_POLICY=$pattern "$bin" --benchmark_repetitions="$reps" \
  --benchmark_out="$out.tmp" --benchmark_out_format=json > "runs/floor/$name.log"
mv "$out.tmp" "$out"
/usr/bin/python3 benchmarks/floor_table.py "$out"
