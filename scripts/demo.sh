#!/usr/bin/env bash
# `make demo`: the toolkit's story on small defaults (~6 min on 2 cores).
#  1. scenes for the three lid shapes;
#  2. optimize a finger gait for the cylinder (Ipopt) and record demos;
#  3. warm-start PPO from the demos briefly (40k steps) and write its report;
#  4. one table per shape: the model-based controllers (gait, MPC, sampling), the
#     baseline and the committed hybrid policies (each shape's own), same
#     evaluator and seeds;
#  5. deploy the cylinder's hybrid policy over DDS to the simulated hand (two
#     processes) at the policy's own rate;
#  6. render the gait and the hybrid policy side by side;
#  7. the Python API: evaluate and plot, export to TorchScript;
#  8. the notebooks on this demo's outputs, then where everything is.
# Budget knobs (the demo test sets them tiny): T2M_DEMO_AGENTS, _STEPS,
# _TRAIN_STEPS, _DEPLOY_S, _RENDER_STEPS, _GAIT_EPISODES; T2M_DEMO_OUT.
set -euo pipefail
step="set-up"
trap 'echo "demo: failed in step $step (exit $?)" >&2' ERR
build=${1:-build}
bin="$build/apps/tac2motion"
out=${T2M_DEMO_OUT:-runs/demo}
agents=${T2M_DEMO_AGENTS:-8}
steps=${T2M_DEMO_STEPS:-600}
train_steps=${T2M_DEMO_TRAIN_STEPS:-40000}
deploy_s=${T2M_DEMO_DEPLOY_S:-10}
render_steps=${T2M_DEMO_RENDER_STEPS:-300}
gait_episodes=${T2M_DEMO_GAIT_EPISODES:-2}
config=configs/tac2motion_cylinder.yaml
hybrid=models/tac2motion_hybrid_cylinder.pt
mkdir -p "$out"

step="1 (scenes)"
echo "== 1. scenes"
for shape in cylinder square hexagon; do
  "$bin" scene export --lid "$shape" --out "$out/scene_$shape.xml"
done
"$bin" scene check --lid cylinder --seconds 5

step="2 (gait)"
echo "== 2. finger gait for the cylinder (Ceres IK, Ipopt NLP), tracked in the env"
"$bin" gait --config "$config" --lid cylinder --out "$out/gait" --episodes "$gait_episodes"

step="3 (warm-started PPO)"
echo "== 3. PPO warm-started from the gait demos, $train_steps steps, and its report"
"$bin" train --config "$config" --out "$out/warm" --force --warm-start "$out/gait" \
  --set ppo.total_steps="$train_steps" --set ppo.bc_weight=0.5 | grep -E "warm start|done"
"$bin" report "$out/warm"
echo "(a short run: the committed hybrids below trained 2M steps the same way)"

step="4 (compare)"
echo "== 4. model-based vs learned, per shape ($agents agents x $steps steps)"
"$bin" compare --config "$config" --lid cylinder,square,hexagon --agents "$agents" \
  --steps "$steps" --out "$out" \
  --method "Gait (model-based open loop)=gait" \
  --method "MPC (model-based closed loop)=mpc" \
  --method "Sampling MPC (model-based on MuJoCo)=sampling" \
  --method "Baseline (cylinder-trained)=models/baseline_cylinder.pt@configs/baseline_cylinder.yaml" \
  --method "Tac2Motion hybrid (per shape)=models/tac2motion_hybrid_{lid}.pt" \
  | sed -n '/^| method/,/^$/p'

step="5 (DDS deploy)"
rate=$("$bin" policy info "$hybrid" | sed -n 's/^  rate *\([0-9.]*\) Hz.*/\1/p')
echo "== 5. deploy $hybrid over DDS at its own rate ($rate Hz): hwsim and deploy, two processes"
domain=$((100 + RANDOM % 50))
"$bin" hwsim --domain "$domain" --config "$config" --duration $((deploy_s + 6)) \
  --summary "$out/hwsim_summary.txt" > "$out/hwsim.log" 2>&1 &
hand=$!
trap 'kill $hand 2>/dev/null || true' EXIT
sleep 1
"$bin" deploy --domain "$domain" --policy "$hybrid" --config "$config" \
  --duration "$deploy_s" --log "$out/deploy_cycles.csv" | tee "$out/deploy.txt"
"$bin" hwsim --echo --domain $((domain + 1)) --duration 8 > "$out/echo.log" 2>&1 &
echo_pid=$!
sleep 1
"$bin" hwping --domain $((domain + 1)) --samples 2000 --csv "$out/rtt.csv"
wait "$echo_pid" || true
wait "$hand" || true
echo "hand: $(cat "$out/hwsim_summary.txt")"

step="6 (video)"
echo "== 6. the gait (left) and the hybrid policy (right), same seed"
"$bin" render --compare gait "$hybrid" --trajectory "$out/gait/trajectory.csv" \
  --steps "$render_steps" --out "$out/side_by_side.mp4"

step="7 (Python API)"
echo "== 7. Python: tac2motion.evaluate + a plot; the policy as TorchScript"
PYTHONPATH="$build/python" /usr/bin/python3 examples/evaluate_policy.py "$hybrid" \
  --lids cylinder --agents "$agents" --steps "$steps" --out "$out/lid_rotation.png"
"$bin" policy export "$hybrid" --out "$out/hybrid_cylinder_torchscript.pt"

step="8 (notebooks)"
echo "== 8. notebooks"
# The notebooks whose data this demo writes (compare.csv, gait/, rtt.csv);
# the training-curve and paper-table notebooks need the long runs'
# outputs (`make notebooks` draws them on the committed sample).
if ! make --no-print-directory notebooks NOTEBOOK_DATA="$(cd "$out" && pwd)" \
    NOTEBOOK_OUT="$(cd "$out" && pwd)/notebooks" \
    NOTEBOOKS="notebooks/comparison.ipynb notebooks/gait.ipynb notebooks/dds_latency.ipynb" \
    > "$out/notebooks.log" 2>&1; then
  echo "demo: step 8 failed: the notebooks did not execute (see $out/notebooks.log)" >&2
  exit 1
fi

cat <<EOF2

demo done; outputs in $out/:
  compare.md, compare.csv        the per-shape table (gait, MPC, sampling MPC, baseline, hybrids) beside the paper's
  gait/trajectory.csv, demos.csv the optimized gait and the demonstrations it recorded
  warm/report.html               the warm-started run's page (curves, config, machine)
  deploy.txt, deploy_cycles.csv  the DDS run at $rate Hz (lid rotation over DDS), per-cycle log
  hwsim_summary.txt, rtt.csv     the hand's safety counters and loop jitter; DDS round trips
  side_by_side.mp4               the gait (left) and the hybrid policy (right), same seed
  lid_rotation.png               from Python (examples/evaluate_policy.py)
  hybrid_cylinder_torchscript.pt torch.jit.load-able policy (normalizer, clip, actor)
  notebooks/                     executed notebooks and figures
EOF2
