#!/usr/bin/env bash
# The paper's table per shape and over seeds, the hybrid per shape and the
# all-lids policy (issue 19), in one resumable command (a macro benchmark,
# not CI: hours of training).
#   benchmarks/paper_table.sh [budget] [hybrid-budget] [build-dir] [out-dir]
# Runs, in an order that fills the table seed by seed (seed 1 of every cell
# first, so a partial run already gives every row):
#   <out>/<method>/<shape>/s<seed>   method baseline | cpr_rr | crr_rr |
#                                    tac2motion (from scratch, `budget`
#                                    steps) | hybrid (Tac2Motion warm-started
#                                    from the shape's best MPC demos,
#                                    `hybrid-budget` steps)
#   <out>/curriculum/<shape>/s<seed> Tac2Motion on the square and the hexagon
#                                    started from the seed's cylinder policy
#                                    (train --init-from), `hybrid-budget` steps
#   <out>/all_lids/all/s<seed>       Tac2Motion on every shape at once
#                                    (configs/tac2motion_all_lids.yaml),
#                                    warm-started from all three demo sets
# Stop it at any point (Ctrl-C: the running trainer saves) and run it again:
# a run with <run>/done is skipped, a started one resumes from its
# checkpoint (one stopped before its first checkpoint starts over), an
# evaluated one keeps its eval*.csv. Every run is evaluated
# with 100 agents x T2M_EVAL_STEPS (600) steps in its training randomization, evaluation
# seed T2M_EVAL_SEED for every method; the tables (markdown + CSV), the
# wall-clock and the curves across seeds are written at the end from
# whatever has finished.
# Run folders stay on the machine; what each finished run measured is kept in
# the repository's record (T2M_RECORD, default benchmarks/paper_table_runs.csv,
# rewritten after every run: commit it). A run in the record whose folder is
# not here is taken from the record, not trained again (delete its rows to
# re-run it); beside it, <record>_curves.csv keeps the finished runs'
# training curves for the notebook (benchmarks/paper_curves.py). The rows
# of the first 32 runs were copied from the per-run table of the README (RS
# to 4 decimals) after their folders were lost with a machine.
# The paper's task (issue 32): T2M_CONFIGS=configs/v2 (the task.version 2
# configs), T2M_EVAL_STEPS=100 (evaluations and demo episodes of 10 s at its 10 Hz,
# as 600 steps are at 60 Hz),
# T2M_SUITE=robustness (each run also gets robustness.csv), and its own
# T2M_RECORD and out-dir. Every config the selected runs need must be in
# T2M_CONFIGS: the script names the missing ones before it runs anything.
# Env: T2M_SEEDS (default "1 2 3"), T2M_VARIANT_SEEDS (CPR+RR and CRR+RR,
# default "1"), T2M_ONLY (a regex on the run path: run only those),
# T2M_BIN (the binary; copy it away from the build tree for long runs),
# T2M_RECORD (see above), T2M_MODEL_BASED (model-based rows, controller:agents,
# default "mpc:100 sampling:16": evaluated like a run, nothing trained),
# T2M_SIM2SIM_EPISODES (default 0, off: else sim2sim over DDS of the first
# seed of every method and shape, EPISODES per reality, named
# <method>_<shape>_s<seed> in T2M_SIM2SIM_RECORD, which it then needs; the
# v2 task's is benchmarks/sim2sim_v2_runs.csv; the tables show the runs of
# that record when it is set). Every finished run also gets
# <run>/report.html with its seeds' curves beside its own. T2M_NOTEBOOK=0
# skips executing the curves notebook (the tests execute it on its sample).
set -euo pipefail
budget=${1:-4000000}
hybrid_budget=${2:-2000000}
build=${3:-build}
out=${4:-runs/paper_table}
bin=${T2M_BIN:-$build/apps/tac2motion}
seeds=${T2M_SEEDS:-1 2 3}
variant_seeds=${T2M_VARIANT_SEEDS:-1}
only=${T2M_ONLY:-.}
eval_seed=${T2M_EVAL_SEED:-7}
record=${T2M_RECORD:-benchmarks/paper_table_runs.csv}
configs=${T2M_CONFIGS:-configs}
eval_steps=${T2M_EVAL_STEPS:-600}  # and the demos' episode length
suite=${T2M_SUITE:-}
model_based=${T2M_MODEL_BASED:-mpc:100 sampling:16}
sim2sim_episodes=${T2M_SIM2SIM_EPISODES:-0}
sim2sim_record=${T2M_SIM2SIM_RECORD:-}
first_seed=${seeds%% *}
export T2M_EVAL_STEPS=$eval_steps  # paper_table.py states it
shapes="cylinder square hexagon"
[ -f "$bin" ] && [ -x "$bin" ] || { echo "paper_table: no binary $bin (build first)" >&2; exit 2; }
if [ "$sim2sim_episodes" -gt 0 ] && [ -z "$sim2sim_record" ]; then
  echo "paper_table: T2M_SIM2SIM_EPISODES needs T2M_SIM2SIM_RECORD (the file that keeps the transfer rows)" >&2
  exit 2
fi

# MPC demonstrations per shape, shared by the hybrid's seeds: the 8 of 32
# episodes that turned the lid furthest (on the square the MPC turns the lid
# in a few episodes only: all 32 average 0.065 rad/s, the best 8 0.165).
demos() {  # shape
  local dir="$out/demos/$1"
  [ -f "$dir/demos.csv" ] && return
  mkdir -p "$out/demos"
  local t0=$SECONDS
  "$bin" gait --config "$configs/tac2motion_$1.yaml" --lid "$1" --controller mpc \
    --out "$dir" --episodes 32 --keep-best 8 --steps "$eval_steps" > "$dir.log" 2>&1
  echo "$((SECONDS - t0))" > "$dir/wall_s"
  echo "demos $1: $(grep -E 'tracked' "$dir.log" | tail -n 1)"
}

# The config a run trains on (the hybrid: Tac2Motion's, warm-started).
config_of() {  # method shape
  case $1 in
    hybrid|curriculum) echo "$configs/tac2motion_$2.yaml" ;;
    all_lids) echo "$configs/tac2motion_all_lids.yaml" ;;
    *) echo "$configs/$1_$2.yaml" ;;
  esac
}

# The runs as "method shape seed" lines, in the order that fills the table
# seed by seed (seed 1 of every cell first).
plan() {
  local seed shape method vseed
  for seed in $seeds; do
    for method in hybrid tac2motion baseline; do
      for shape in $shapes; do echo "$method $shape $seed"; done
    done
    # The polygons from the seed's cylinder policy (train --init-from).
    for shape in $shapes; do
      [ "$shape" = cylinder ] || echo "curriculum $shape $seed"
    done
    if [ -f "$configs/tac2motion_all_lids.yaml" ]; then echo "all_lids all $seed"; fi
    for vseed in $variant_seeds; do
      [ "$vseed" = "$seed" ] || continue
      for method in cpr_rr crr_rr; do
        for shape in $shapes; do echo "$method $shape $seed"; done
      done
    done
  done
}

# True if the record holds the run (the all-lids run: any of its lids).
recorded() {  # method shape seed
  [ -f "$record" ] && awk -F, -v m="$1" -v s="$2" -v n="$3" \
    'NR > 1 && $1 == m && ($3 == s || s == "all") && $4 == n { found = 1 }
     END { exit !found }' "$record"
}

tables() {
  /usr/bin/python3 "$(dirname "$0")/paper_table.py" "$out" "$budget" "$hybrid_budget" "$record" \
    ${sim2sim_record:+"$sim2sim_record"}
}

train() {  # method shape seed
  local method=$1 shape=$2 seed=$3
  local dir="$out/$method/$shape/s$seed"
  [[ "$dir" =~ $only ]] || return 0
  if [ ! -f "$dir/done" ] && recorded "$method" "$shape" "$seed"; then
    echo "$method/$shape/s$seed: in $record (its folder is not here); delete its rows there to run it again"
    return 0
  fi
  if [ ! -f "$dir/done" ]; then
    local config steps=$budget extra=()
    config=$(config_of "$method" "$shape")
    [ "$method" = hybrid ] && steps=$hybrid_budget
    [ "$method" = curriculum ] && steps=$hybrid_budget
    # Warm starts clone the demos once, then keep a decaying BC term (the
    # same --set on resume: it is part of the experiment).
    if [ "$method" = hybrid ] || [ "$method" = all_lids ]; then
      extra=(--set ppo.bc_weight=0.5)
    fi
    if [ -f "$dir/checkpoint.pt" ]; then
      extra+=(--resume)
    elif [ -d "$dir" ]; then
      # A folder without a checkpoint was stopped before its first one:
      # nothing to continue, so it starts over.
      extra+=(--force)
    fi
    # On --resume the demos feed the BC term only (no second cloning).
    case $method in
      curriculum)
        local from="$out/tac2motion/cylinder/s$seed/policy.pt"
        [ -f "$from" ] || { echo "curriculum/$shape/s$seed: needs $from (train tac2motion/cylinder/s$seed first)" >&2; exit 2; }
        [ -f "$dir/checkpoint.pt" ] || extra+=(--init-from "$from") ;;
      hybrid)
        demos "$shape"
        extra+=(--warm-start "$out/demos/$shape") ;;
      all_lids)
        for s in $shapes; do demos "$s"; done
        extra+=(--warm-start "$out/demos/cylinder,$out/demos/square,$out/demos/hexagon") ;;
    esac
    mkdir -p "$(dirname "$dir")"
    echo "$(date +%H:%M) $method/$shape/s$seed: training to $steps steps ${extra[*]}"
    "$bin" train --config "$config" --out "$dir" "${extra[@]}" \
      --set ppo.total_steps="$steps" --set ppo.seed="$seed" >> "$dir.log" 2>&1 || {
      rc=$?
      echo "$method/$shape/s$seed: train exited $rc ($(tail -n 1 "$dir.log")); see $dir.log" >&2
      exit "$rc"
    }
    touch "$dir/done"
  fi
  evaluate "$dir" "$shape"
  tables > /dev/null  # the record has the run as soon as it is evaluated
  [ "$seed" = "$first_seed" ] && transfer "$dir" "$method" "$shape" "$seed"
  report "$dir"
}

# The run's page, with the other seeds of its method and shape as curves.
report() {  # run-dir
  local dir=$1 others=()
  for other in "$(dirname "$dir")"/s*/; do
    other=${other%/}
    [ "$other" != "$dir" ] && [ -f "$other/metrics.csv" ] && others+=(--seeds "$other")
  done
  "$bin" report "$dir" "${others[@]}" > /dev/null
}

# Sim2sim over DDS into every shipped reality (one seed per method and shape).
transfer() {  # run-dir method shape seed
  local dir=$1 name="$2_$3_s$4"
  [ "$sim2sim_episodes" -gt 0 ] && [ ! -f "$dir/sim2sim.csv" ] || return 0
  local lid_env=()
  [ "$3" = all ] && lid_env=(T2M_LID=cylinder)
  echo "$(date +%H:%M) $name: sim2sim, $sim2sim_episodes episodes per reality"
  env "${lid_env[@]}" T2M_BIN="$bin" T2M_NAME="$name" bash "$(dirname "$0")/sim2sim.sh" \
    "$dir/policy.pt" "$sim2sim_episodes" "$build" "$dir/sim2sim" > "$dir/sim2sim.log" 2>&1
  /usr/bin/python3 "$(dirname "$0")/sim2sim_table.py" "$sim2sim_record" \
    "$dir/sim2sim/sim2sim.csv" > /dev/null
  cp "$dir/sim2sim/sim2sim.csv" "$dir/sim2sim.csv"
}

# A model-based controller on a shape: evaluated as a run is, one "seed".
model_row() {  # controller agents shape
  local dir="$out/$1/$3/s1"
  [[ "$dir" =~ $only ]] || return 0
  if [ ! -f "$dir/eval.csv" ]; then
    mkdir -p "$dir"
    echo "$(date +%H:%M) $1/$3: eval, $2 agents"
    "$bin" eval --controller "$1" --config "$(config_of hybrid "$3")" --lid "$3" \
      --agents "$2" --steps "$eval_steps" --seed "$eval_seed" --csv "$dir/eval.csv" \
      > "$dir/eval.log" 2>&1 || { echo "$1/$3: eval failed, see $dir/eval.log" >&2; exit 1; }
  fi
  touch "$dir/done"
  tables > /dev/null
}

evaluate() {  # run-dir shape
  local dir=$1 shape=$2
  run_eval() {  # csv lids extra...
    local csv=$1 lids=$2; shift 2
    [ -f "$dir/$csv" ] && return
    "$bin" eval --policy "$dir/policy.pt" --lid "$lids" --agents 100 --steps "$eval_steps" \
      --seed "$eval_seed" --csv "$dir/$csv" "$@" > "$dir/${csv%.csv}.log" 2>&1
  }
  if [ "$shape" = all ]; then
    run_eval eval.csv cylinder,square,hexagon
    run_eval eval_r30.csv cylinder,square,hexagon --set lid.radius=0.030
    run_eval eval_r45.csv cylinder,square,hexagon --set lid.radius=0.045
  else
    run_eval eval.csv "$shape"
  fi
  # The robustness table on the run's first lid (the all-lids run: cylinder).
  if [ -n "$suite" ] && [ ! -f "$dir/robustness.csv" ]; then
    local lid=$shape
    [ "$shape" = all ] && lid=cylinder
    "$bin" eval --policy "$dir/policy.pt" --lid "$lid" --suite "$suite" --agents 100 \
      --steps "$eval_steps" --seed "$eval_seed" --csv "$dir/robustness.csv" \
      > "$dir/robustness.log" 2>&1
  fi
}

# Every config the selected runs need, checked before hours of training (a
# missing one would stop the script at its run, after the ones before it).
missing=$( {
  plan | while read -r method shape seed; do
    [[ "$out/$method/$shape/s$seed" =~ $only ]] || continue
    config_of "$method" "$shape"
  done
  for controller in $model_based; do  # model_row: the shape's Tac2Motion task
    for shape in $shapes; do
      if [[ "$out/${controller%%:*}/$shape/s1" =~ $only ]]; then config_of hybrid "$shape"; fi
    done
  done
} | sort -u | while read -r config; do [ -f "$config" ] || echo "$config"; done | tr '\n' ' ')
if [ -n "$missing" ]; then
  echo "paper_table: no config ${missing% } (T2M_CONFIGS=$configs)" >&2
  exit 2
fi
mkdir -p "$out"
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; budget $budget, hybrid $hybrid_budget"

for controller in $model_based; do
  for shape in $shapes; do model_row "${controller%%:*}" "${controller##*:}" "$shape"; done
done
# fd 3: the trainer and evaluations must not read the plan from stdin.
while read -r -u 3 method shape seed; do train "$method" "$shape" "$seed"; done 3< <(plan)

tables
if [ "${T2M_NOTEBOOK:-1}" = 1 ] && command -v jupyter-nbconvert > /dev/null; then
  if T2M_DATA="$(realpath "$out")" jupyter-nbconvert --to notebook --execute \
    --output-dir "$out" notebooks/paper_table.ipynb > "$out/notebook.log" 2>&1; then
    echo "curves: $out/paper_table.ipynb, $out/curves_*.png"
  else
    echo "paper_table: the curves notebook failed, see $out/notebook.log" >&2
    exit 1
  fi
fi
