#!/usr/bin/env bash
# The receding-horizon NLP MPC per shape: SR / RS / RT over AGENTS agents
# (eval, 10 s, evaluation seed 7), the cycle MPC beside it in the same run,
# and its re-solves in closed loop (env rollout, one env, one thread: used,
# failed, late, median and p95 of every re-solve), then the re-solve time
# from predicted states on one core (build/benchmarks/receding_resolve).
#   bash benchmarks/receding_mpc.sh [AGENTS] [BUILD] [OUT]
# T2M_PLANNER_SET: the --planner-set line (default: the committed defaults);
# T2M_CONFIG_DIR: configs (v1) or configs/v2; T2M_SHAPES; T2M_BIN;
# T2M_CONTROLLERS (default: receding mpc).
set -euo pipefail
agents=${1:-100}
build=${2:-build}
out=${3:-runs/receding_mpc}
bin=${T2M_BIN:-$build/apps/tac2motion}
shapes=${T2M_SHAPES:-cylinder hexagon square}
configs=${T2M_CONFIG_DIR:-configs}
read -r -a planner <<<"${T2M_PLANNER_SET:-}"
set_args=()
for s in "${planner[@]}"; do set_args+=(--planner-set "$s"); done
mkdir -p "$out"
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; $(date -u +%F)"
echo "planner: ${T2M_PLANNER_SET:-defaults}; configs: $configs"
taskset -c 0 "$build/benchmarks/receding_resolve" 40 4 0 | grep -v "^  "
for shape in $shapes; do
  config=$configs/tac2motion_${shape}.yaml
  taskset -c 0 "$bin" env rollout --config "$config" --controller receding \
    "${set_args[@]}" --envs 1 --threads 1 --steps 600 2>/dev/null |
    grep -E "env 0: receding" | sed "s/^ *env 0:/$shape closed loop (one core):/"
  for controller in ${T2M_CONTROLLERS:-receding mpc}; do
    csv=$out/${shape}_${controller}.csv
    extra=()
    [[ $controller == receding ]] && extra=("${set_args[@]}")
    "$bin" eval --config "$config" --lid "$shape" --controller "$controller" \
      "${extra[@]}" --agents "$agents" --steps 600 --seed 7 --threads 2 \
      --csv "$csv" 2>/dev/null | grep -E "^\| $controller " |
      sed "s/^/$shape: /"
  done
done
