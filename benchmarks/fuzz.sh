#!/usr/bin/env bash
# Coverage-guided fuzzing of the parsers and the hand's command validation
# with libFuzzer (Debian's clang), under AddressSanitizer and
# UndefinedBehaviorSanitizer. Builds each harness of tests/fuzz/ with its
# sources, seeds a corpus from the shipped files, runs it for `seconds` and
# prints executions, corpus size and whether anything crashed.
#   benchmarks/fuzz.sh [seconds per target, default 600] [out-dir] [targets]
# Exit status 1 if any target crashed or a sanitizer reported.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
out=${2:-runs/fuzz}
targets=${3:-env_config,train_config,bridge_config,gait_schedule,trajectory_csv,hand_safety,demos_csv,checkpoint,policy_file,reality,robustness_suite,method_spec}
cxx=${CXX_FUZZ:-clang++}
# The task versions' data files compiled in (sim/CMakeLists.txt generates
# the header from sim/task/versions/*.yaml): a configured build's copy.
generated=${T2M_GENERATED:-build/sim/generated}
[ -f "$generated/sim/task/task_version_files.h" ] ||
  { echo "fuzz: no $generated/sim/task/task_version_files.h (configure a build first, or set T2M_GENERATED)"; exit 2; }
command -v "$cxx" > /dev/null || { echo "fuzz: $cxx not found (apt-get install clang libclang-rt-dev)"; exit 2; }
mkdir -p "$out"
flags=(-std=c++17 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined
       -fno-sanitize-recover=undefined -w -I. -I"$generated" -I/usr/include/eigen3
       -DT2M_TOOLKIT_VERSION=\"fuzz\")
# The env config and what its declared fields pull in (the lid-shape
# registry with its geometry, the encoder registry, the reward weights).
sim_params=(sim/task/env_config.cc sim/task/env_params.cc sim/task/env_fields.cc
            sim/task/task_version.cc
            sim/task/reward.cc sim/task/reward_terms.cc
            sim/scene/scene_params.cc sim/scene/scene_fields.cc
            sim/scene/lid_shape.cc sim/scene/lid_shapes/*.cc
            sim/scene/lid_profile.cc sim/scene/xml_element.cc
            sim/sensing/tactile_encoder_registry.cc sim/sensing/tactile_encoder.cc
            common/config_bindings.cc common/config_fields.cc common/input_file.cc
            common/xml_escape.cc)
hand=(hw/hand_safety.cc hw/joint_map.cc sim/scene/shadow_hand_spec.cc)
declare -A sources=(
  [env_config]="${sim_params[*]}"
  [train_config]="rl/train_config.cc rl/ppo_params.cc ${sim_params[*]}"
  [bridge_config]="hw/bridge_config.cc hw/bridge_fields.cc common/config_bindings.cc common/config_fields.cc common/input_file.cc ${hand[*]}"
  [gait_schedule]="optimization/gait/gait_schedule.cc common/config_bindings.cc common/input_file.cc sim/scene/shadow_hand_spec.cc"
  [trajectory_csv]="optimization/gait/trajectory_io.cc common/atomic_file.cc common/input_file.cc sim/scene/shadow_hand_spec.cc"
  [hand_safety]="${hand[*]}"
  [demos_csv]="rl/demo_dataset.cc common/input_file.cc"
  [checkpoint]="rl/zip_integrity.cc rl/policy_controller.cc rl/checkpoint.cc rl/checkpoint_header.cc rl/actor_critic.cc rl/running_stats.cc common/atomic_file.cc common/input_file.cc sim/task/action_space.cc sim/scene/shadow_hand_spec.cc"
  [policy_file]="rl/zip_integrity.cc rl/policy_file.cc rl/checkpoint.cc rl/checkpoint_header.cc rl/actor_critic.cc rl/running_stats.cc common/atomic_file.cc sim/task/observation_layout.cc ${sim_params[*]}"
  [reality]="hw/reality.cc ${sim_params[*]}"
  [robustness_suite]="sim/eval/robustness_suite.cc sim/eval/rotation_metrics.cc ${sim_params[*]}"
  [method_spec]="apps/method_spec.cc"
)
# libtorch (not instrumented; its own allocations are not ours to leak-check)
torch_flags=(-I/usr/include/torch/csrc/api/include -ltorch -ltorch_cpu -lc10 -lz)
declare -A uses_torch=([demos_csv]=1 [checkpoint]=1 [policy_file]=1)
# Inputs larger than the default 4 KB (a real policy file is ~23 KB).
declare -A max_len=([policy_file]=65536)
declare -A seeds=(
  [env_config]="configs/*.yaml"
  [train_config]="configs/*.yaml"
  [bridge_config]="configs/bridge/*.yaml"
  [gait_schedule]="configs/gaits/*.yaml"
  [trajectory_csv]="notebooks/sample/gait/trajectory.csv"
  [hand_safety]=""
  [demos_csv]=""
  [checkpoint]=""
  [policy_file]="tests/fuzz/seeds/tiny_policy.pt"
  [reality]="configs/reality/*.yaml"
  [robustness_suite]="configs/robustness/*.yaml"
  [method_spec]=""
)
failed=0
printf "%-16s %10s %8s %8s  %s\n" target execs corpus seconds result
for t in ${targets//,/ }; do
  bin="$out/${t}_fuzzer"
  extra=()
  leaks=1
  if [ -n "${uses_torch[$t]:-}" ]; then extra=("${torch_flags[@]}"); leaks=0; fi
  # shellcheck disable=SC2086
  "$cxx" "${flags[@]}" "tests/fuzz/${t}_fuzzer.cc" ${sources[$t]} -lyaml-cpp "${extra[@]}" -o "$bin" \
    2> "$out/$t.build.log" || { echo "$t: build failed, see $out/$t.build.log"; failed=1; continue; }
  corpus="$out/corpus_$t"
  mkdir -p "$corpus"
  # shellcheck disable=SC2086
  for f in ${seeds[$t]}; do [ -f "$f" ] && cp "$f" "$corpus/"; done
  log="$out/$t.log"
  rc=0
  ASAN_OPTIONS=detect_leaks=$leaks:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$bin" "$corpus" -max_total_time="$seconds" -max_len="${max_len[$t]:-4096}" -timeout=10 \
    -artifact_prefix="$out/${t}_" -print_final_stats=1 > "$log" 2>&1 || rc=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  files=$(find "$corpus" -type f | wc -l)
  result="0 crashes"
  if [ "$rc" -ne 0 ] || grep -q "ERROR: \(AddressSanitizer\|libFuzzer\)\|runtime error:" "$log"; then
    result="FAILED (rc $rc), see $log"
    failed=1
  fi
  printf "%-16s %10s %8s %8s  %s\n" "$t" "$execs" "$files" "$seconds" "$result"
done
exit $failed
