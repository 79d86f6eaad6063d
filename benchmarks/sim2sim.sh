#!/usr/bin/env bash
# Sim-to-sim transfer over DDS: deploys a policy (or a registered controller)
# at its own rate into every reality in configs/reality/ (physics and links
# it never trained on, and `trained`: its training physics drawn per
# episode), EPISODES episodes each from evenly spread start angles, a new
# hwsim per episode (a randomized reality's draw is hwsim --seed i+1). Per
# reality: RS (rad/s, hwsim's true lid angle over the time it ran), SR over
# DDS (first revolution within the shape's limit), RT, commands rejected by
# the hand, watchdog trips, deploy deadline misses; then the fraction of
# realities with SR >= 0.5. Deploy gets --any-actuation: a policy trained on
# one J1/J2 actuation deployed onto the other is one of the transfers
# measured.
#   benchmarks/sim2sim.sh POLICY.pt|CONTROLLER [EPISODES] [BUILD] [OUT]
# Environment: T2M_LID (a controller's lid, or the policy's lid to deploy
# on; default: the policy's own, cylinder for a controller), T2M_CONFIG (a
# controller's env config), T2M_RATE (a controller's rate, Hz; default 60),
# T2M_REALITIES (regex on reality names), T2M_PARALLEL (episodes at once,
# each on its own DDS domain; default 2), T2M_BIN, T2M_NAME (the controller's
# name in the table; default: the policy file's or controller's name).
set -euo pipefail
what=${1:?usage: sim2sim.sh POLICY.pt|CONTROLLER [EPISODES] [BUILD] [OUT]}
episodes=${2:-20}
build=${3:-build}
bin=${T2M_BIN:-$build/apps/tac2motion}
name=${T2M_NAME:-$(basename "$what" .pt)}
out=${4:-runs/sim2sim/$name}
parallel=${T2M_PARALLEL:-2}
filter=${T2M_REALITIES:-.}
mkdir -p "$out/episodes"

if [[ -f "$what" ]]; then
  info=$("$bin" policy info "$what")
  rate=$(awk '/^  rate /{print $2}' <<<"$info")
  lid=${T2M_LID:-$(awk '/^  task  /{print $2}' <<<"$info")}
  [[ "$lid" == one ]] && lid=cylinder  # an all-lids policy: its cylinder
  who=(--policy "$what")
  rate_flag=()  # deploy runs a policy at its own rate
  hand_env=(--policy "$what")
  # hwsim builds its hand from the policy's config: a coupled policy's
  # realities are coupled hands unless one says otherwise.
  grep -q "^  actuation   coupled" <<<"$info" && trained_hand=real
else
  rate=${T2M_RATE:-60}
  rate_flag=(--rate "$rate")
  lid=${T2M_LID:-cylinder}
  who=(--controller "$what")
  hand_env=()
  [[ -n "${T2M_CONFIG:-}" ]] && who+=(--config "$T2M_CONFIG") &&
    hand_env=(--config "$T2M_CONFIG")
fi
case "$lid" in cylinder) limit=2.5 ;; square) limit=5.0 ;; hexagon) limit=3.5 ;;
  *) echo "sim2sim: unknown lid '$lid'" >&2; exit 1 ;; esac
seconds=${T2M_EPISODE_S:-$limit}
trained_hand=${trained_hand:-sim}
echo "sim2sim: $name on the $lid lid at $rate Hz, $episodes episodes of $seconds s per reality"

# One episode: hwsim with the reality, deploy until `seconds`, then stop the
# hand with SIGINT (its summary is written on the way out).
run_episode() {
  local reality=$1 i=$2 domain=$3
  local tag angle hand_pid deploy_hand=$trained_hand
  tag=$(basename "$reality" .yaml)_$i
  angle=$(awk -v i="$i" -v n="$episodes" 'BEGIN{printf "%.4f", 6.283185307*i/n}')
  # A coupled hand takes J0 commands, as the real one does.
  grep -q "hand.actuation: *coupled" "$reality" && deploy_hand=real
  grep -q "hand.actuation: *independent" "$reality" && deploy_hand=sim
  # `trained` is the training env over DDS: the env's policy-side noise and
  # latencies too, drawn per episode (deploy --training-noise).
  local noise=()
  [[ "$(basename "$reality" .yaml)" == trained ]] && noise=(--training-noise --noise-seed $((i + 1)))
  "$bin" hwsim --domain "$domain" "${hand_env[@]}" --lid "$lid" \
    --reality "$reality" --lid-angle "$angle" --seed $((i + 1)) \
    --summary "$out/episodes/$tag.hand.txt" > "$out/episodes/$tag.hand.log" 2>&1 &
  hand_pid=$!
  if ! "$bin" deploy --domain "$domain" "${who[@]}" --lid "$lid" "${rate_flag[@]}" "${noise[@]}" \
      --hand "$deploy_hand" --any-actuation --duration "$seconds" --state-timeout 20 \
      > "$out/episodes/$tag.deploy.txt" 2>&1; then
    echo "sim2sim: deploy failed in $tag (see $out/episodes/$tag.deploy.txt)" >&2
  fi
  kill -INT "$hand_pid" 2>/dev/null || true
  wait "$hand_pid" 2>/dev/null || true
}

slot=0
base=$((100 + RANDOM % 60))
for reality in configs/reality/*.yaml; do
  grep -Eq "$filter" <<<"$(basename "$reality" .yaml)" || continue
  for ((i = 0; i < episodes; i++)); do
    run_episode "$reality" "$i" $((base + slot)) &
    slot=$(((slot + 1) % parallel))
    ((slot == 0)) && wait
  done
done
wait

/usr/bin/python3 benchmarks/sim2sim_summary.py "$out" "$limit" "$name" "$lid" "$rate" "$seconds"
