#!/usr/bin/env bash
# The report of a real run folder, rendered by headless Chromium: every
# figure the command says it wrote is laid out with a drawn line.
# Usage: report_render_test.sh TAC2MOTION SOURCE_DIR
set -euo pipefail
bin=$1 src=$2
browser=$(command -v chromium || command -v chromium-browser || true)
[ -n "$browser" ] || { echo "chromium not found (scripts/install-deps.sh installs it)"; exit 1; }
run=$(mktemp -d)
trap 'rm -rf "$run"' EXIT
# A run folder: a committed policy's training log and config, plus an eval.
cp "$src/models/tac2motion_hybrid_cylinder.metrics.csv" "$run/metrics.csv"
"$bin" eval --policy "$src/models/tac2motion_hybrid_cylinder.pt" --lid cylinder \
  --agents 2 --steps 60 --csv "$run/eval.csv" > /dev/null
said=$("$bin" report "$run")
echo "$said"
figures=$(sed -n 's/.*: \([0-9]*\) figures, \([0-9]*\) tables.*/\1/p' <<< "$said")
tables=$(sed -n 's/.*: \([0-9]*\) figures, \([0-9]*\) tables.*/\2/p' <<< "$said")
[ "$figures" -ge 8 ] || { echo "expected at least 8 figures, got '$figures'"; exit 1; }
[ "$tables" -eq 1 ] || { echo "expected the eval table, got '$tables'"; exit 1; }
dom=$(timeout 120 "$browser" --headless --no-sandbox --disable-gpu \
  --virtual-time-budget=5000 --dump-dom "file://$run/report.html" 2>/dev/null)
drawn=$(grep -o 'data-drawn="[0-9]*/[0-9]*"' <<< "$dom" || true)
echo "chromium: $drawn"
[ "$drawn" = "data-drawn=\"$figures/$figures\"" ] || { echo "not every figure was drawn"; exit 1; }
timeout 120 "$browser" --headless --no-sandbox --disable-gpu --window-size=1400,2000 \
  --screenshot="$run/page.png" "file://$run/report.html" > /dev/null 2>&1
[ "$(stat -c %s "$run/page.png")" -gt 20000 ] || { echo "the screenshot is empty"; exit 1; }
echo "report rendered: $figures figures drawn"
