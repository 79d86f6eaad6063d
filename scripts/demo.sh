#!/usr/bin/env bash
# `make demo`: the hybrid pipeline end to end on small defaults (~3 min).
#  1. scenes for the three lid shapes;
#  2. optimize a finger gait for the cylinder (Ipopt) and record demos;
#  3. warm-start PPO from the demos and fine-tune briefly (40k steps);
#  4. compare the gait controller, the committed policies and the
#     warm-started one on the paper's metrics (same evaluator and seeds);
#  5. deploy the committed policy over DDS to the simulated hand (two
#     processes) and report the lid rotation achieved over DDS;
#  6. render a rollout to video, draw the notebooks.
set -euo pipefail
step="set-up"
trap 'echo "demo: failed in step $step (exit $?)" >&2' ERR
build=${1:-build}
bin="$build/apps/tac2motion"
out=${T2M_DEMO_OUT:-runs/demo}
config=configs/tac2motion_cylinder.yaml
mkdir -p "$out"
step="1 (scenes)"
echo "== 1. scenes"
for shape in cylinder square hexagon; do
  "$bin" scene export --lid "$shape" --out "$out/scene_$shape.xml"
done
"$bin" scene check --lid cylinder --seconds 5

step="2 (gait)"
echo "== 2. finger gait for the cylinder (Ceres IK, Ipopt NLP), tracked in the env"
"$bin" gait --config "$config" --lid cylinder --out "$out/gait" --episodes 2

step="3 (warm-started PPO)"
echo "== 3. PPO warm-started from the gait demos, 40k steps"
"$bin" train --config "$config" --out "$out/warm" --force --warm-start "$out/gait" \
  --set ppo.total_steps=40000 --set ppo.bc_weight=0.5 | grep -E "warm start|done"

step="4 (compare)"
echo "== 4. compare (10 agents per shape, 10 s each)"
"$bin" compare --config "$config" --lid cylinder,square,hexagon --agents 10 --out "$out" \
  --method "Gait (model-based)=gait" \
  --method "MPC (closed loop)=mpc" \
  --method "Baseline=models/baseline_cylinder.pt@configs/baseline_cylinder.yaml" \
  --method "Tac2Motion=models/tac2motion_cylinder.pt" \
  --method "Tac2Motion warm start (40k demo steps)=$out/warm/policy.pt" | tail -n 8

step="5 (DDS deploy)"
echo "== 5. deploy over DDS: hwsim and deploy in two processes (10 Hz, 10 s)"
domain=$((100 + RANDOM % 50))
"$bin" hwsim --domain "$domain" --config "$config" --duration 16 \
  --summary "$out/hwsim_summary.txt" > "$out/hwsim.log" 2>&1 &
hand=$!
trap 'kill $hand 2>/dev/null || true' EXIT
sleep 1
"$bin" deploy --domain "$domain" --policy models/tac2motion_cylinder.pt --config "$config" \
  --duration 10 --log "$out/deploy_cycles.csv" | tee "$out/deploy.txt"
"$bin" hwsim --echo --domain $((domain + 1)) --duration 8 > "$out/echo.log" 2>&1 &
echo_pid=$!
sleep 1
"$bin" hwping --domain $((domain + 1)) --samples 2000 --csv "$out/rtt.csv"
wait "$echo_pid" || true
wait "$hand" || true
echo "hand: $(cat "$out/hwsim_summary.txt")"

step="6 (video and notebooks)"
echo "== 6. video and notebooks"
"$bin" render --compare gait models/tac2motion_cylinder.pt \
  --trajectory "$out/gait/trajectory.csv" --steps 300 --out "$out/side_by_side.mp4" \
  || echo "(render skipped: no EGL/ffmpeg)"
# The notebooks whose data this demo writes (compare.csv, gait/, rtt.csv);
# the training-curve and paper-table notebooks need the long runs'
# outputs (`make notebooks` draws them on the committed sample).
if ! make --no-print-directory notebooks NOTEBOOK_DATA="$(cd "$out" && pwd)" \
    NOTEBOOK_OUT="$(cd "$out" && pwd)/notebooks" \
    NOTEBOOKS="notebooks/comparison.ipynb notebooks/gait.ipynb notebooks/dds_latency.ipynb" \
    > "$out/notebooks.log" 2>&1; then
  echo "demo: step 6 failed: the notebooks did not execute (see $out/notebooks.log)" >&2
  exit 1
fi
echo "notebooks executed on $out"

cat <<EOF2

demo outputs in $out/:
  scene_*.xml                    generated MJCF scenes
  gait/trajectory.csv            the optimized gait (knots, contacts, joint targets)
  gait/demos.csv, lid_angle.csv  demonstrations and the tracked lid angle
  warm/{policy.pt,metrics.csv}   the warm-started PPO run
  compare.md, compare.csv        RS / RT / SR table beside the paper's; curves.csv
  deploy.txt, deploy_cycles.csv  the DDS run (lid rotation over DDS), per-cycle log
  hwsim_summary.txt, rtt.csv     the hand's safety counters and loop jitter; round trips
  side_by_side.mp4               the gait (left) and the committed policy (right), same seed
  notebooks/                     executed notebooks and figures
EOF2
