#!/usr/bin/env bash
# Learning quality and time to solve (macro benchmark, not CI; resumable:
# stop it at any point and run it again, finished runs are skipped).
#   benchmarks/time_to_solve.sh [runs] [steps] [build-dir] [out-dir]
# `runs` is a comma-separated list of <shape>_<start>_<mode>_s<seed>:
#   shape  cylinder | hexagon | square      start  scratch | warm
#   mode   overlap | sync (ppo.overlap)     seed   the PPO seed
# e.g. cylinder_scratch_overlap_s1,cylinder_scratch_sync_s1. Each run keeps
# its policy at every checkpoint (--keep-policies); each kept policy is
# evaluated (100 agents, 600 steps, the training randomization), and the
# run is solved at the first policy with evaluation SR >= 0.9. Prints per
# run: steps and training wall-clock (metrics.csv wall_s) to that policy.
# Warm runs clone 8 gait episodes on their shape first (BC weight 0.5).
# T2M_TRAIN_SET=key=value adds one --set to every run (use its own out-dir).
set -euo pipefail
runs=${1:-cylinder_scratch_overlap_s1,cylinder_scratch_sync_s1}
steps=${2:-2000000}
build=${3:-build}
out=${4:-runs/time_to_solve}
bin=${T2M_BIN:-$build/apps/tac2motion}
threshold=${T2M_SOLVED_SR:-0.9}
mkdir -p "$out"

for run in ${runs//,/ }; do
  IFS=_ read -r shape start mode seed <<< "$run"
  seed=${seed#s}
  config=configs/tac2motion_$shape.yaml
  dir="$out/$run"
  [ -f "$config" ] || { echo "$run: no $config" >&2; exit 2; }
  [[ "$mode" == overlap || "$mode" == sync ]] || { echo "$run: mode?" >&2; exit 2; }
  overlap=true; [ "$mode" = sync ] && overlap=false
  done_steps=0
  [ -f "$dir/metrics.csv" ] && done_steps=$(tail -n 1 "$dir/metrics.csv" | cut -d, -f2)
  if ! [[ "$done_steps" =~ ^[0-9]+$ ]] || [ "$done_steps" -lt "$steps" ]; then
    extra=()
    if [ -f "$dir/checkpoint.pt" ]; then
      extra=(--resume)
    elif [ "$start" = warm ]; then
      demos="$out/demos_$shape"
      [ -f "$demos/demos.csv" ] || "$bin" gait --config "$config" --lid "$shape" \
        --out "$demos" --episodes 8 > "$demos.log" 2>&1
      extra=(--warm-start "$demos" --set ppo.bc_weight=0.5)
    fi
    echo "$run: training to $steps steps ${extra[*]}"
    "$bin" train --config "$config" --out "$dir" --keep-policies "${extra[@]}" \
      --set ppo.total_steps="$steps" --set ppo.seed="$seed" \
      --set ppo.overlap="$overlap" ${T2M_TRAIN_SET:+--set $T2M_TRAIN_SET} > "$dir.log" 2>&1
  fi
  # Evaluate the kept policies in order of steps (cached in solve.csv).
  [ -f "$dir/solve.csv" ] || echo "steps,sr,rs" > "$dir/solve.csv"
  solved=""
  for at in $(ls "$dir"/policies | sed -n 's/^policy_\([0-9]*\)\.pt$/\1/p' | sort -n); do
    policy="$dir/policies/policy_$at.pt"
    line=$(grep "^$at," "$dir/solve.csv" || true)
    if [ -z "$line" ]; then
      "$bin" eval --policy "$policy" --config "$dir/config.yaml" --lid "$shape" \
        --agents 100 --steps 600 --csv "$dir/eval_$at.csv" > /dev/null
      line=$(tail -n 1 "$dir/eval_$at.csv" |
        awk -F, -v at="$at" '{printf "%s,%s,%s", at, $9, $4}')
      echo "$line" >> "$dir/solve.csv"
    fi
    sr=$(echo "$line" | cut -d, -f2)
    if awk -v s="$sr" -v t="$threshold" 'BEGIN {exit !(s >= t)}'; then
      solved=$at; break
    fi
  done
  if [ -n "$solved" ]; then
    wall=$(awk -F, -v at="$solved" 'NR == 1 {for (i = 1; i <= NF; ++i) if ($i == "wall_s") c = i}
      NR > 1 && $2 == at {print $c}' "$dir/metrics.csv")
    echo "$run: solved (SR >= $threshold) after $solved steps, training wall-clock ${wall} s"
  else
    echo "$run: not solved within $(tail -n 1 "$dir/solve.csv" | cut -d, -f1) steps (SR $(tail -n 1 "$dir/solve.csv" | cut -d, -f2))"
  fi
done

# Curves of every run in the out-dir for notebooks/training_curves.ipynb:
# batch RS and training success per iteration, and the evaluated SR of each
# kept policy, with the run's shape, start, mode and seed.
{
  echo "run,shape,start,mode,seed,env_steps,wall_s,rs,episodes_done,episodes_revolved"
  for m in "$out"/*/metrics.csv; do
    run=$(basename "$(dirname "$m")")
    IFS=_ read -r shape start mode seed <<< "$run"
    awk -F, -v tag="$run,$shape,$start,$mode,${seed#s}" '
      NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
      { print tag "," $c["env_steps"] "," $c["wall_s"] "," $c["rs"] "," \
          $c["episodes_done"] "," $c["episodes_revolved"] }' "$m"
  done
} > "$out/trainer_curves.csv.tmp" && mv "$out/trainer_curves.csv.tmp" "$out/trainer_curves.csv"
{
  echo "run,shape,start,mode,seed,env_steps,eval_sr,eval_rs"
  for s in "$out"/*/solve.csv; do
    run=$(basename "$(dirname "$s")")
    IFS=_ read -r shape start mode seed <<< "$run"
    tail -n +2 "$s" | sed "s/^/$run,$shape,$start,$mode,${seed#s},/"
  done
} > "$out/trainer_evals.csv.tmp" && mv "$out/trainer_evals.csv.tmp" "$out/trainer_evals.csv"
echo "wrote $out/trainer_curves.csv and $out/trainer_evals.csv"
