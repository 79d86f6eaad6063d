#!/usr/bin/env bash
# What the soft finger costs in a grasping env step, in one run: the env
# with the virtual torque integrated exactly (the default), with CVODE (the
# reference), and off, alternated REPS times; medians of policy steps/s and
# the soft finger's share of the env step (1 - off/on in time per step).
#   benchmarks/soft_finger_cost.sh [POLICY] [REPS] [BIN]
set -euo pipefail
cd "$(dirname "$0")/.."
policy=${1:-models/tac2motion_hybrid_cylinder.pt}
reps=${2:-3}
bin=${3:-build/apps/tac2motion}
envs=${T2M_ENVS:-128}
steps=${T2M_STEPS:-200}
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; $envs envs x $steps steps, 2 threads, $policy"
declare -A runs
for ((r = 0; r < reps; r++)); do
  for s in exact cvode off; do
    if [ "$s" = off ]; then set=virtual_torque.mode=off; else set=virtual_torque.integrator=$s; fi
    rate=$("$bin" env rollout --policy "$policy" --envs "$envs" --threads 2 \
      --steps "$steps" --set "$set" 2>&1 | sed -n 's/^ *\([0-9]*\) policy steps\/s.*/\1/p')
    runs[$s]+="$rate "
  done
done
median() { tr ' ' '\n' | grep . | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
off=$(echo "${runs[off]}" | median)
for s in exact cvode off; do
  m=$(echo "${runs[$s]}" | median)
  share=$(awk -v on="$m" -v off="$off" 'BEGIN {printf "%.1f", 100 * (1 - on / off)}')
  echo "$s: ${runs[$s]}-> median $m policy steps/s; soft finger $share% of the env step"
done
