#!/usr/bin/env bash
# Builds the fuzz preset (clang, libFuzzer, ASan + UBSan) and runs each importer's fuzz
# target for a while on a copy of its corpus, so tests/fuzz is never written. Exits 1
# if any target reports a finding (crash, sanitizer report, uncaught exception, leak,
# an input over 10 s or 2 GiB); the inputs are kept in build-fuzz/findings/TARGET/.
# Not part of ctest. Needs clang: scripts/install-deps.sh --fuzz. docs/limits.md, "Fuzzing".
#
#   scripts/fuzz-smoke.sh [SECONDS]     (default 30 per target)
set -euo pipefail

seconds=${1:-30}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j2

work=$(mktemp -d "${TMPDIR:-/tmp}/vkphong-fuzz-smoke-XXXXXX")
trap 'rm -rf "$work"' EXIT

status=0
for target in gltf obj; do
  corpus="$work/corpus-$target"
  findings="build-fuzz/findings/$target"
  cp -r "tests/fuzz/$target" "$corpus"
  # Inputs that once were findings run first, each time (tests/fuzz/README.md).
  case $target in
    gltf) cp tests/fuzz/regressions/*.gl[tb]* "$corpus"/ 2>/dev/null || true ;;
    obj) cp tests/fuzz/regressions/*.obj "$corpus"/ 2>/dev/null || true ;;
  esac
  rm -rf "$findings"  # this run's findings only
  mkdir -p "$findings" "$work/tmp-$target"
  echo "fuzz-smoke: fuzz_$target for ${seconds} s on $(ls "$corpus" | wc -l) seeds"
  # The targets write their scratch files under TMPDIR: a folder removed with $work
  # even when a crash skips their own clean-up.
  if ! TMPDIR="$work/tmp-$target" UBSAN_OPTIONS=print_stacktrace=1 "build-fuzz/fuzz/fuzz_$target" "$corpus" \
      -dict="fuzz/$target.dict" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
      -artifact_prefix="$findings/" -print_final_stats=1 >"$work/log-$target" 2>&1; then
    status=1
    echo "fuzz-smoke: fuzz_$target FOUND a problem; input(s) in $findings/:"
    ls -l "$findings"
    # The report: from the sanitizer's or libFuzzer's first line of it on, or else the
    # log's end (libFuzzer refusing its options, a build problem).
    report=$(sed -n '/==ERROR\|runtime error\|==WARNING\|deadly signal\|ALARM\|out-of-memory/,$p' "$work/log-$target")
    if [[ -n $report ]]; then head -n 80 <<<"$report"; else tail -n 20 "$work/log-$target"; fi
  else
    tail -n 12 "$work/log-$target" | grep -E '^(stat::|Done|#)' || true
    echo "fuzz-smoke: fuzz_$target clean"
  fi
done
exit "$status"
