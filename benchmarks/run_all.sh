#!/usr/bin/env bash
# Runs the micro-benchmarks with repetitions and prints medians.
set -euo pipefail
build=${1:-build}
"$build/benchmarks/sim_benchmark" --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true --benchmark_min_time=0.5 | grep -E "median|Benchmark"
"$build/benchmarks/gait_benchmark" | grep -E "median|Benchmark|GraspIk"
