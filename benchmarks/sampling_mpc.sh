#!/usr/bin/env bash
# The sampling MPC per shape: SR / RS / RT over AGENTS agents (eval, 10 s,
# evaluation seed 7, not a training seed), the open-loop gait and the NLP
# MPC beside it in the same run, and the plan time on one core (env rollout,
# one env, one thread: the median and p95 of every plan).
#   bash benchmarks/sampling_mpc.sh [AGENTS] [BUILD] [OUT]
# T2M_PLANNER_SET: the --planner-set line (default: the committed defaults);
# T2M_CONFIG_DIR: configs (v1) or configs/v2; T2M_SHAPES; T2M_BIN.
set -euo pipefail
agents=${1:-100}
build=${2:-build}
out=${3:-runs/sampling_mpc}
bin=${T2M_BIN:-$build/apps/tac2motion}
shapes=${T2M_SHAPES:-cylinder hexagon square}
configs=${T2M_CONFIG_DIR:-configs}
read -r -a planner <<<"${T2M_PLANNER_SET:-}"
set_args=()
for s in "${planner[@]}"; do set_args+=(--planner-set "$s"); done
mkdir -p "$out"
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; $(date -u +%F)"
echo "planner: ${T2M_PLANNER_SET:-defaults}; configs: $configs"
for shape in $shapes; do
  config=$configs/tac2motion_${shape}.yaml
  "$bin" env rollout --config "$config" --controller sampling "${set_args[@]}" \
    --envs 1 --threads 1 --steps 600 | grep -E "env 0: sampling" |
    sed "s/^ *env 0:/$shape plan time (one core):/"
  for controller in sampling gait; do
    csv=$out/${shape}_${controller}.csv
    extra=()
    [[ $controller == sampling ]] && extra=("${set_args[@]}")
    "$bin" eval --config "$config" --lid "$shape" --controller "$controller" \
      "${extra[@]}" --agents "$agents" --steps 600 --seed 7 --threads 2 \
      --csv "$csv" | grep -E "^\| $controller " |
      sed "s/^/$shape: /"
  done
done
