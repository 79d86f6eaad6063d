#!/usr/bin/env bash
# `make demo`: builds the scene for each lid shape, settles it, then runs the
# scripted squeeze-and-rotate controller in the batched env and summarizes.
set -euo pipefail
build=${1:-build}
bin="$build/apps/tac2motion"
out=${T2M_DEMO_OUT:-runs/demo}
mkdir -p "$out"
for shape in cylinder square hexagon; do
  "$bin" scene export --lid "$shape" --out "$out/scene_$shape.xml"
  "$bin" scene check --lid "$shape" --seconds 10
done
for shape in cylinder square hexagon; do
  "$bin" env rollout --config "configs/tac2motion_$shape.yaml" --controller scripted \
    --envs 8 --threads 2 --steps 300
done
echo "demo outputs: generated MJCF in $out/"
