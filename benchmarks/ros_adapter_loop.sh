#!/usr/bin/env bash
# The real-hand path on this machine with the fake Shadow driver: roscore,
# tests/hw/fake_shadow_driver (roscpp, /joint_states at 100 Hz),
# `tac2motion ros-adapter` (60 Hz) and `tac2motion deploy` with the committed
# cylinder policy at 10 Hz (--hand real --tactile kinematic) for N seconds.
# Prints the adapter's and deploy's loop figures, how old the driver's state
# was at each adapter tick (ROS hop) and how old the adapter's DDS state was
# at each deploy cycle (DDS hop), median and p95.
# Usage: benchmarks/ros_adapter_loop.sh [seconds] [build]
set -euo pipefail
seconds=${1:-20}
build=${2:-build}
bin=$build/apps/tac2motion
driver=$build/tests/hw/fake_shadow_driver
[ -x "$driver" ] || { echo "no $driver: build with ROS 1 installed" >&2; exit 1; }
out=$(mktemp -d)
pids=()
# SIGINT: roscore then stops its rosmaster and rosout too.
cleanup() {
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$out"
}
trap cleanup EXIT
port=$(( 20000 + RANDOM % 20000 ))
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOME=$out ROS_LOG_DIR=$out
domain=$(( 60 + RANDOM % 40 ))

echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores"
roscore -p "$port" > "$out/roscore.log" 2>&1 & pids+=($!)
"$driver" > "$out/driver.log" 2>&1 & pids+=($!)
"$bin" ros-adapter --domain "$domain" --driver-timeout 60 \
  --summary "$out/adapter.txt" > "$out/adapter.log" 2>&1 & adapter=$!
pids+=($adapter)
"$bin" deploy --domain "$domain" --policy models/tac2motion_cylinder.pt \
  --hand real --tactile kinematic --duration "$seconds" --state-timeout 60 \
  --log "$out/deploy.csv" > "$out/deploy.log" 2>&1
kill -INT "$adapter"; wait "$adapter" || true
echo "deploy: $(grep '^deploy (' "$out/deploy.log")"
echo "adapter: $(cat "$out/adapter.txt")"
awk -F, 'NR>1 {print $4}' "$out/deploy.csv" | sort -g | awk '{a[NR]=$1}
  END {printf "age of the DDS joint state when deploy used it: median %.1f ms, p95 %.1f ms (%d cycles)\n",
       a[int((NR+1)/2)], a[int(0.95*NR+0.5)], NR}'
