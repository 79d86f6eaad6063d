#!/usr/bin/env bash
# Retrains the committed cylinder policies on the current task (macro
# benchmark, not CI) and evaluates them; resumable: stop it at any point and
# run it again, finished runs are skipped and unfinished ones resume from
# their last checkpoint.
#   benchmarks/retrain_cylinder.sh [steps] [build-dir] [out-dir] [runs]
# `runs` (default: all, in this order) picks a comma-separated subset, so
# two instances can share the machine (the update leaves a core idle).
# Runs (seed 1, the same budget each):
#   tac2motion        the full reward, virtual torque on (auto)
#   baseline          Lin et al.'s reward (virtual torque off: auto)
#   tac2motion_warm   tac2motion warm-started from gait demos (1.5M steps)
#   tac2motion_no_vt  the virtual-torque ablation (virtual_torque=off)
set -euo pipefail
steps=${1:-9000000}
build=${2:-build}
out=${3:-runs/retrain}
runs=${4:-tac2motion,baseline,tac2motion_warm,tac2motion_no_vt}
warm_steps=${T2M_WARM_STEPS:-1500000}
bin=${T2M_BIN:-$build/apps/tac2motion}
mkdir -p "$out"

# Trains `name` unless it already reached its budget; resumes when a
# checkpoint exists. Extra arguments go to `train`.
train() {
  local name=$1 config=$2 budget=$3
  shift 3
  [[ ",$runs," == *",$name,"* ]] || return 0
  local dir="$out/$name" resume=()
  if [ -f "$dir/metrics.csv" ]; then
    local done_steps
    done_steps=$(tail -n 1 "$dir/metrics.csv" | cut -d, -f2)
    if [[ "$done_steps" =~ ^[0-9]+$ ]] && [ "$done_steps" -ge "$budget" ]; then
      echo "$name: done ($done_steps steps)"
      return
    fi
  fi
  [ -f "$dir/checkpoint.pt" ] && resume=(--resume)
  echo "$name: training to $budget steps ${resume[*]}"
  /usr/bin/time -f "$name wall %e s" -a -o "$out/wall_clock.txt" \
    "$bin" train --config "$config" --out "$dir" "${resume[@]}" \
    --set ppo.total_steps="$budget" "$@" > "$dir.log" 2>&1
  tail -n 1 "$dir.log"
}

train tac2motion configs/tac2motion_cylinder.yaml "$steps"
train baseline configs/baseline_cylinder.yaml "$steps"
[[ ",$runs," != *",tac2motion_warm,"* ]] || [ -f "$out/demos/demos.csv" ] ||
  "$bin" gait --config configs/tac2motion_cylinder.yaml --lid cylinder \
    --out "$out/demos" --episodes 8 > "$out/demos.log" 2>&1
warm=()
[ -f "$out/tac2motion_warm/checkpoint.pt" ] || warm=(--warm-start "$out/demos")
train tac2motion_warm configs/tac2motion_cylinder.yaml "$warm_steps" \
  "${warm[@]}" --set ppo.bc_weight=0.5
train tac2motion_no_vt configs/tac2motion_cylinder.yaml "$steps" \
  --set virtual_torque=off

for name in ${runs//,/ }; do
  config=configs/tac2motion_cylinder.yaml
  [ "$name" = baseline ] && config=configs/baseline_cylinder.yaml
  extra=()
  [ "$name" = tac2motion_no_vt ] && extra=(--set virtual_torque=off)
  "$bin" eval --policy "$out/$name/policy.pt" --config "$config" \
    --lid cylinder,square,hexagon --agents 100 "${extra[@]}" \
    --csv "$out/$name/eval.csv" > "$out/$name.eval.txt"
  echo "== $name"
  cat "$out/$name.eval.txt"
done

# Every method side by side, each in the env it was trained in (the run's
# config.yaml; the baseline's has no virtual torque), same seeds.
[[ ",$runs," == *",tac2motion_warm,"* ]] || exit 0
methods=(--method "Gait (model-based)=gait")
for name in baseline tac2motion tac2motion_no_vt tac2motion_warm; do
  [ -f "$out/$name/policy.pt" ] || continue
  label=$name
  case $name in
    baseline) label="Baseline" ;;
    tac2motion) label="Tac2Motion" ;;
    tac2motion_no_vt) label="Tac2Motion without the virtual torque" ;;
    tac2motion_warm) label="Tac2Motion + gait warm start" ;;
  esac
  methods+=(--method "$label=$out/$name/policy.pt@$out/$name/config.yaml")
done
"$bin" compare --config configs/tac2motion_cylinder.yaml \
  --lid cylinder,square,hexagon --agents 100 --out "$out/compare" "${methods[@]}"
