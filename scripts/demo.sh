#!/usr/bin/env bash
# `make demo`: the main job on small defaults.
#  1. build the scene for each lid shape, export it, settle it;
#  2. run the scripted squeeze-and-rotate controller in the batched env;
#  3. a short PPO run (to show training, checkpoints and metrics);
#  4. evaluate the committed trained policy (models/) and the scripted
#     controller with the paper's metrics.
set -euo pipefail
build=${1:-build}
bin="$build/apps/tac2motion"
out=${T2M_DEMO_OUT:-runs/demo}
mkdir -p "$out"
echo "== 1. scenes"
for shape in cylinder square hexagon; do
  "$bin" scene export --lid "$shape" --out "$out/scene_$shape.xml"
  "$bin" scene check --lid "$shape" --seconds 10
done
echo "== 2. scripted controller in the environment"
for shape in cylinder square hexagon; do
  "$bin" env rollout --config "configs/tac2motion_$shape.yaml" --controller scripted \
    --envs 8 --threads 2 --steps 300
done
echo "== 3. a short PPO run (40k steps)"
"$bin" train --config configs/tac2motion_cylinder.yaml --out "$out/train" \
  --set ppo.total_steps=40000 | tail -n 2
echo "== 4. evaluation (RS, RT, SR), 20 agents per shape"
"$bin" eval --controller scripted --config configs/tac2motion_cylinder.yaml \
  --lid cylinder --agents 20 --csv "$out/eval_scripted.csv"
if [ -f models/tac2motion_cylinder.pt ]; then
  "$bin" eval --policy models/tac2motion_cylinder.pt --config configs/tac2motion_cylinder.yaml \
    --lid cylinder,square,hexagon --agents 20 --csv "$out/eval_policy.csv"
else
  echo "models/tac2motion_cylinder.pt not found: train one with benchmarks/train_compare.sh"
fi
echo "demo outputs: $out/ (scene_*.xml, train/{policy.pt,checkpoint.pt,metrics.csv}, eval_*.csv)"
