#!/usr/bin/env bash
# `make demo`'s steps on a tiny budget: every step succeeds and leaves the
# outputs its summary lists. Usage: demo_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd) src=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cd "$src"
T2M_DEMO_OUT="$out" T2M_DEMO_AGENTS=2 T2M_DEMO_STEPS=60 T2M_DEMO_TRAIN_STEPS=2048 \
  T2M_DEMO_DEPLOY_S=2 T2M_DEMO_RENDER_STEPS=20 T2M_DEMO_GAIT_EPISODES=1 \
  bash scripts/demo.sh "$build" > "$out.log" 2>&1 || { cat "$out.log"; rm -f "$out.log"; exit 1; }
log=$(cat "$out.log"); rm -f "$out.log"
fail() { echo "$log"; echo "demo test: $*"; exit 1; }
grep -q "^demo done; outputs in" <<< "$log" || fail "no closing summary"
for f in compare.md compare.csv gait/trajectory.csv warm/report.html deploy.txt \
         deploy_cycles.csv side_by_side.mp4 lid_rotation.png \
         hybrid_cylinder_torchscript.pt notebooks/comparison.ipynb; do
  [ -s "$out/$f" ] || fail "missing $f"
done
# Four methods on three shapes, the hybrid row from each shape's own policy.
[ "$(grep -c ',cylinder,\|,square,\|,hexagon,' "$out/compare.csv")" -eq 15 ] || fail "compare.csv rows"
grep -q "Tac2Motion hybrid (per shape),hexagon" "$out/compare.csv" || fail "hybrid row"
grep -q "Sampling MPC (model-based on MuJoCo),square" "$out/compare.csv" || fail "sampling row"
grep -q "at its own rate (60 Hz)" <<< "$log" || fail "deploy rate is not the policy's"
echo "demo steps passed on a tiny budget"
