#!/usr/bin/env bash
# Fails if a function in src/ is over 60 lines: clang-tidy's readability-function-size
# (LineThreshold 60) over every src/ file in build/compile_commands.json, headers under
# src/ included. Not part of ctest (clang-tidy parses each file again: minutes, not
# seconds). Needs clang-tidy (Debian: clang-tidy) and a configured build
# (cmake --preset default). docs/architecture.md, "Keeping it so".
#
#   scripts/function-size.sh [JOBS]     (default 2)
set -euo pipefail

jobs=${1:-2}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

[ -f build/compile_commands.json ] || { echo "function-size: no build/compile_commands.json (run cmake --preset default)" >&2; exit 2; }
command -v clang-tidy >/dev/null || { echo "function-size: clang-tidy not found (apt-get install clang-tidy)" >&2; exit 2; }

config='{Checks: "-*,readability-function-size", WarningsAsErrors: "*",
  CheckOptions: [{key: readability-function-size.LineThreshold, value: 60}]}'

# The src/ files the build compiles (third-party sources and tests are not ours to split).
files=$(python3 -c 'import json, sys
for entry in json.load(open("build/compile_commands.json")):
    f = entry["file"]
    if f.startswith(sys.argv[1] + "/src/"): print(f)' "$root" | sort -u)

report=$(mktemp "${TMPDIR:-/tmp}/vkphong-function-size-XXXXXX")
trap 'rm -f "$report"' EXIT
status=0
printf '%s\n' $files | xargs -P "$jobs" -n 4 clang-tidy -p build --quiet --config="$config" \
    --header-filter="^$root/src/" >"$report" 2>/dev/null || status=$?

# A header's function is reported once per file including it: each warning once.
grep -E "warning:|error:" "$report" | grep "function-size" | sort -u || true
if [ "$status" -ne 0 ]; then
    echo "function-size: functions over 60 lines (split them into named steps)" >&2
    exit 1
fi
echo "function-size: no function in src/ over 60 lines"
