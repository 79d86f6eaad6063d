#!/usr/bin/env bash
# DDS bridge figures on loopback: command-to-state round trip (p50/p99/max
# over 10,000 samples, against `hwsim --echo`), then a 60 s run of hwsim +
# deploy (trained policy at 10 Hz): deadline misses of the 10 Hz loop and
# wake-up jitter of the 60 Hz hand loop. Targets: p99 round trip < 1 ms,
# zero missed 10 Hz deadlines, 60 Hz p99 jitter < 2 ms.
#   benchmarks/dds_latency.sh [build-dir] [out-dir] [seconds]
set -euo pipefail
build=${1:-build}
out=${2:-runs/dds_latency}
seconds=${3:-60}
bin=${T2M_BIN:-$build/apps/tac2motion}
domain=$((200 + RANDOM % 30))
mkdir -p "$out"

"$bin" hwsim --echo --domain "$domain" --duration 60 > "$out/echo.log" 2>&1 &
echo_pid=$!
sleep 1
"$bin" hwping --domain "$domain" --samples 10000 --rate 1000 --csv "$out/rtt.csv" | tee "$out/ping.txt"
kill "$echo_pid" 2>/dev/null || true
wait "$echo_pid" 2>/dev/null || true

"$bin" hwsim --domain "$domain" --duration $((seconds + 8)) \
  --config configs/tac2motion_cylinder.yaml --summary "$out/hwsim_summary.txt" \
  > "$out/hwsim.log" 2>&1 &
hand_pid=$!
sleep 1
"$bin" deploy --domain "$domain" --policy models/tac2motion_cylinder.pt \
  --config configs/tac2motion_cylinder.yaml --duration "$seconds" \
  --log "$out/deploy_cycles.csv" | tee "$out/deploy.txt"
wait "$hand_pid"
echo "hand: $(cat "$out/hwsim_summary.txt")"
