#!/usr/bin/env bash
# Training throughput on the lid task (not CI), all figures from this one
# run so that they share the machine's state:
#   1. the batched env alone (the same config, envs and worker threads as
#      training), median of 3: uniform random actions, and the N(0,1)
#      clipped actions an untrained actor sends (the physics load training
#      starts with);
#   2. PPO training for N iterations, synchronous (ppo.overlap=false) and
#      overlapped (ppo.overlap=true), medians per iteration after warm-up;
#   3. the MuJoCo floor on 2 threads: mj_step alone from states a trained
#      policy of the same rate recorded (floor_benchmark, cylinder).
# Prints every rate also in simulated seconds per wall second (comparable
# across policy rates), training ÷ env (the issue's target is >= 0.8), the
# 20M-step projection and where an iteration's time goes.
# Usage: benchmarks/training_throughput.sh [iterations] [build] [train options...]
# Env: T2M_CONFIG (default configs/tac2motion_cylinder.yaml, 60 Hz; the
# paper's 10 Hz task: configs/v2/tac2motion_cylinder.yaml), T2M_FLOOR_POLICY
# (the floor's policy, {shape} for the lid; default the v1 hybrid, for v2:
# models/v2/tac2motion_hybrid_{shape}.pt).
set -euo pipefail
iterations=${1:-60}
build=${2:-build}
shift $(( $# < 2 ? $# : 2 ))  # the rest are train options, e.g. --set ppo.mini_epochs=2
bin=$build/apps/tac2motion
config=${T2M_CONFIG:-configs/tac2motion_cylinder.yaml}
default_floor_policy='models/tac2motion_hybrid_{shape}.pt'  # braces: not in ${:-}
floor_policy=${T2M_FLOOR_POLICY:-$default_floor_policy}
envs=256 threads=2
for option in "$@"; do  # the env alone must match the trainer's envs/threads
  case $option in
    ppo.num_envs=*) envs=${option#*=} ;;
    ppo.threads=*) threads=${option#*=} ;;
  esac
done
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }

echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; $config"
env_alone() {  # controller -> "policy-steps/s sim-s/s", medians of 3
  local rollouts
  rollouts=$(for _ in 1 2 3; do
    "$bin" env rollout --config "$config" --envs "$envs" --threads "$threads" \
      --steps 100 --controller "$1" | sed -n 's/^ *\([0-9]*\) policy steps\/s (\([0-9.]*\) sim-s\/s).*/\1 \2/p'
  done)
  echo "$(echo "$rollouts" | cut -d' ' -f1 | median) $(echo "$rollouts" | cut -d' ' -f2 | median)"
}
read -r env_sps env_sim <<<"$(env_alone random)"
echo "batched env alone: $env_sps policy steps/s, $env_sim sim-s/s ($envs envs, $threads threads, random actions)"
# The same env under the actions an untrained actor sends (N(0,1) clipped:
# a third of them saturated), the physics load early training sees.
read -r gauss_sps gauss_sim <<<"$(env_alone gaussian)"
echo "batched env alone, an untrained actor's actions (gaussian): $gauss_sps policy steps/s, $gauss_sim sim-s/s"

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
samples=$(( envs * 16 ))
for overlap in false true; do
  run="$out/overlap_$overlap"
  "$bin" train --config "$config" --out "$run" "$@" --set ppo.overlap=$overlap \
    --set ppo.total_steps=$(( iterations * samples )) \
    --set ppo.checkpoint_every=100000 > /dev/null
  # Columns by name; skip the first 10 iterations (normalizers, allocator).
  /usr/bin/awk -F, -v mode="$overlap" -v env_sps="$env_sps" -v gauss_sps="$gauss_sps" '
    NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    NR > 11 { n++; for (k in c) v[k, n] = $c[k] }
    function med(k,   i, j, t, a) {
      for (i = 1; i <= n; ++i) a[i] = v[k, i]
      for (i = 2; i <= n; ++i) for (j = i; j > 1 && a[j-1] > a[j]; --j) { t = a[j]; a[j] = a[j-1]; a[j-1] = t }
      return n % 2 ? a[(n+1)/2] : (a[n/2] + a[n/2+1]) / 2
    }
    END {
      sps = med("steps_per_s")
      printf "training, %s: %.0f policy steps/s (%.1f sim-s/s) = %.2f x the env alone (%.2f x under gaussian actions); 20M steps in %.0f min\n",
        mode == "true" ? "overlapped" : "synchronous", sps, med("sim_s_per_s"), sps / env_sps, sps / gauss_sps, 20e6 / sps / 60
      printf "  per iteration: physics %.3f s, inference %.3f s (collection%s), update %.3f s (forward %.3f, backward %.3f, clip+Adam %.3f), learner waiting %.3f s\n",
        med("t_physics"), med("t_inference"), mode == "true" ? " in the worker thread" : "",
        med("t_update"), med("t_forward"), med("t_backward"), med("t_optimizer"), med("t_wait")
    }' "$run/metrics.csv"
done

# The floor: mj_step alone from a trained policy's states, both threads.
floor=$(T2M_FLOOR_POLICY=$floor_policy "$build/benchmarks/floor_benchmark" \
  --benchmark_filter='BM_Floor/0/real_time/threads:2' --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true 2>/dev/null |
  sed -n 's/^BM_Floor.*_median .*sim_s_per_s=\([0-9.k]*\)\/s.*/\1/p')
[ -n "$floor" ] || { echo "training_throughput: the floor benchmark gave no figure ($floor_policy)" >&2; exit 1; }
echo "MuJoCo floor (cylinder, 2 threads, $floor_policy's states): $floor sim-s/s;" \
  "the env alone is $(awk -v e="$env_sim" -v f="$floor" 'BEGIN {sub(/k$/, "e3", f); printf "%.2f", e / f}') of it"
