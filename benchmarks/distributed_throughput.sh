#!/usr/bin/env bash
# Distributed PPO on this machine (not CI), all figures from this one run:
#   1. the gradient all-reduce alone (allreduce_benchmark, 2 ranks, loopback);
#   2. training for N iterations as 1 rank × 2 env threads (256 envs,
#      minibatch 2048) and as 2 ranks × 1 thread (`--nproc 2`, 128 envs and
#      minibatch 1024 each: the same 4096 samples and 2048-sample gradient
#      steps per iteration), medians after 5 warm-up iterations;
#   3. a projection of steps/s for 4, 16 and 64 such machines, one rank each,
#      on a 10 Gb/s network, from the measured compute per iteration and a
#      ring all-reduce model (stated as a projection, not a measurement).
# Usage: benchmarks/distributed_throughput.sh [iterations] [build]
set -euo pipefail
iterations=${1:-60}
build=${2:-build}
bin=$build/apps/tac2motion
config=configs/tac2motion_cylinder.yaml
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
# Median of a metrics.csv column (by name) over iterations after warm-up.
column() {
  awk -F, -v name="$2" 'NR==1 {for (i=1;i<=NF;i++) if ($i==name) c=i; next}
    NR>6 {print $c}' "$1" | median
}

echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores"
allreduce_ms=$("$build/benchmarks/allreduce_benchmark" \
  --benchmark_filter='TwoRanks/0/' 2>/dev/null |
  awk '/_median/ {print $2; exit}')
floats=$("$build/benchmarks/allreduce_benchmark" --benchmark_filter='TwoRanks/0/' \
  2>/dev/null | sed -n 's/.*_median.*floats=\([0-9.]*\)k.*/\1/p' | head -1)
echo "gradient all-reduce, 2 ranks on loopback: $allreduce_ms ms median (${floats}k floats)"

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
samples=4096
common=(--config "$config" --set ppo.total_steps=$(( iterations * samples ))
        --set ppo.checkpoint_every=100000)
"$bin" train "${common[@]}" --out "$out/one" --set ppo.num_envs=256 \
  --set ppo.threads=2 --set ppo.minibatch_size=2048 > /dev/null
"$bin" train "${common[@]}" --out "$out/two" --nproc 2 --set ppo.num_envs=128 \
  --set ppo.threads=1 --set ppo.minibatch_size=1024 > /dev/null
one=$(column "$out/one/metrics.csv" steps_per_s)
two=$(column "$out/two/metrics.csv" steps_per_s)
t_all=$(column "$out/two/metrics.csv" t_allreduce)
t_update_two=$(column "$out/two/metrics.csv" t_update)
echo "1 rank  x 2 threads: $one steps/s"
echo "2 ranks x 1 thread : $two steps/s"
awk -v one="$one" -v two="$two" -v t="$t_all" -v s=$samples -v u="$t_update_two" 'BEGIN {
  it = s / two
  printf "2 ranks: %.3f s per iteration, %.3f s of it in collectives (%.0f%%, incl. waiting for the other rank), update %.3f s; 2 ranks / 1 rank = %.2f\n", it, t, 100 * t / it, u, two / one }'

# Projection: W machines like this one, 1 rank × 2 threads each, 4096
# samples per rank per iteration. Per iteration: 8 gradient all-reduces of
# B bytes (ring: 2(W-1)/W·B over the link, 2(W-1) latency hops) costing at
# least the measured loopback time each, and 8 small ones (normalizers,
# advantages, metrics, stop vote) that are latency bound.
awk -v one="$one" -v ms="$allreduce_ms" -v floats="$floats" -v s=$samples 'BEGIN {
  bytes = floats * 1000 * 4; link = 10e9 / 8; hop = 50e-6
  compute = s / one
  printf "projection (10 Gb/s, %.0f us per hop, %.2f MB gradient, compute %.3f s/iteration):\n", hop * 1e6, bytes / 1e6, compute
  for (i = 1; i <= 3; i++) {
    W = (i == 1 ? 4 : (i == 2 ? 16 : 64))
    big = ms / 1000 + 2 * (W - 1) / W * bytes / link + 2 * (W - 1) * hop
    small = 2 * (W - 1) * hop
    comm = 8 * big + 8 * small
    printf "  %2d machines: %7.0f steps/s (%.0f%% of linear), %.3f s communication per iteration\n", W, W * s / (compute + comm), 100 * compute / (compute + comm), comm
  }
}'
