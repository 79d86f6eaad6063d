#!/usr/bin/env bash
# `make lint`: every C++ file clang-formatted (.clang-format), and clang-tidy
# with the checks in .clang-tidy over every translation unit of the build.
# Usage: scripts/lint.sh [build-dir]   (the build dir needs a configure run:
# it holds compile_commands.json and the generated DDS sources)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
jobs="${JOBS:-2}"

mapfile -t files < <(git ls-files '*.h' '*.cc')
echo "lint: clang-format on ${#files[@]} files"
if ! clang-format --dry-run -Werror "${files[@]}"; then
  echo "lint: run 'make format' to fix the formatting above" >&2
  exit 1
fi

[ -f "$build/compile_commands.json" ] || {
  echo "lint: $build/compile_commands.json missing (run make build first)" >&2
  exit 1
}
echo "lint: clang-tidy on $(grep -c '"file"' "$build/compile_commands.json") translation units, $jobs jobs"
log="$build/clang-tidy.log"
root="$(pwd)"
# Only our sources (generated DDS code in the build dir is not ours).
run-clang-tidy -p "$build" -quiet -j "$jobs" \
  "$root/(common|model|sim|optimization|rl|hw|apps|python|tests|benchmarks)/" > "$log" 2>&1 || true
if sed 's/\x1b\[[0-9;]*m//g' "$log" | grep -E "(warning|error): " ; then
  echo "lint: clang-tidy found the problems above (full log: $log)" >&2
  exit 1
fi
echo "lint: clean"
