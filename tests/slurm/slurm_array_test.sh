#!/usr/bin/env bash
# issue 11's Slurm test: a 4-task `sbatch --array=0-3` sweep of the robot arm on a
# private one-machine cluster (tests/slurm/cluster.sh), each task picking its shard from
# SLURM_ARRAY_TASK_ID/MIN/COUNT alone. Checks that frames 0000..0011 exist exactly once
# (no other file, no temporary left), that each equals in pixels the same frame of a
# single-process run of the sweep without Slurm, and that the merged manifests list each
# index once with its file and sha256, each task's manifest holding exactly its shard.
#
#   tests/slurm/slurm_array_test.sh VKPHONG SCENE
#
# Exit 0 pass, 1 fail (with the cluster's logs), 77 skipped: the daemons cannot run here.
set -euo pipefail

(($# == 2)) || { echo "usage: $0 VKPHONG SCENE" >&2; exit 2; }
vkphong=$(realpath "${VKPHONG_TEST_BINARY:-$1}")  # VKPHONG_TEST_BINARY: another build
scene=$(realpath "$2")
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
frames=12  # theta 6 values x phi 2 values
sweep=(--sweep theta=-90:90:6 --sweep phi=0:60:2 --width 128 --height 128)

# shellcheck source=SCRIPTDIR/lib.sh
source "$here/lib.sh"
slurm_test_begin slurm-array

# The reference: one process, no Slurm (no SLURM_ or JOB_COMPLETION_INDEX variable).
mkdir "$tmp/single"
clean_env=(env -u JOB_COMPLETION_INDEX)
for v in $(compgen -e); do
  [[ $v == SLURM_* ]] && clean_env+=(-u "$v")
done
timeout 120 "${clean_env[@]}" "$vkphong" capture "$scene" "${sweep[@]}" -o "$tmp/single/%04d.png" ||
  fail "single-process sweep failed (status $?)"

slurm_cluster_start

out=$tmp/out
mkdir "$out"
{
  echo '#!/bin/bash'
  echo 'set -euo pipefail'
  printf 'exec %q capture %q' "$vkphong" "$scene"
  printf ' %q' "${sweep[@]}" -o "$out/%04d.png"
  printf ' --manifest %q' "$out/manifest-"
  # shellcheck disable=SC2016 # the task expands it
  echo '"$SLURM_ARRAY_TASK_ID.jsonl"'
} >"$tmp/job.sh"
# The tasks inherit this environment (sbatch --export=ALL): lavapipe, validation on.
timeout 240 sbatch --wait --quiet --array=0-3 --job-name=vkphong-sweep --chdir="$tmp" \
  --output="$out/task-%a.log" "$tmp/job.sh" ||
  fail "sbatch --wait failed or timed out (status $?)"

# Exactly the frames, the four manifests and the four task logs: nothing else.
expected=()
for ((i = 0; i < frames; i++)); do expected+=("$(printf %04d.png "$i")"); done
for i in 0 1 2 3; do expected+=("manifest-$i.jsonl" "task-$i.log"); done
actual=$(cd "$out" && find . -mindepth 1 -printf '%P\n' | LC_ALL=C sort)
wanted=$(printf '%s\n' "${expected[@]}" | LC_ALL=C sort)
[[ $actual == "$wanted" ]] || fail "files in the output folder differ from the expected set:
$(diff <(echo "$wanted") <(echo "$actual") || true)"

for ((i = 0; i < frames; i++)); do
  name=$(printf %04d.png "$i")
  said=$("$vkphong" compare "$out/$name" "$tmp/single/$name" 2>&1) ||
    fail "frame $name from the array differs in pixels from the single-process run: $said"
done

# The merged manifests: each index once, its file, its sha256; task k listed shard k of 4
# (frames floor(k*12/4) .. floor((k+1)*12/4)-1).
cat "$out"/manifest-*.jsonl >"$tmp/merged.jsonl"
python3 - "$out" "$frames" "$tmp/merged.jsonl" <<'EOF' || fail "the manifests are wrong (above)"
import hashlib, json, os, sys
out, frames, merged = sys.argv[1], int(sys.argv[2]), sys.argv[3]
errors = []
seen = {}
for line in open(merged):
    e = json.loads(line)
    seen.setdefault(e["index"], []).append(e)
if sorted(seen) != list(range(frames)):
    errors.append(f"indices listed: {sorted(seen)}, expected 0..{frames - 1}")
for index, entries in sorted(seen.items()):
    if len(entries) != 1:
        errors.append(f"index {index} listed {len(entries)} times")
    e = entries[0]
    want = os.path.join(out, f"{index:04d}.png")
    if os.path.realpath(e["file"]) != os.path.realpath(want):
        errors.append(f"index {index}: file {e['file']!r}, expected {want!r}")
    elif hashlib.sha256(open(want, "rb").read()).hexdigest() != e["sha256"]:
        errors.append(f"index {index}: sha256 {e['sha256']} is not the file's")
    # The product, phi (the last sweep) varying fastest.
    p = e.get("parameters", {})
    want_p = {"theta": -90 + 36 * (index // 2), "phi": 60 * (index % 2)}
    if any(abs(p.get(k, float("nan")) - v) > 1e-4 for k, v in want_p.items()) or "time" not in e:
        errors.append(f"index {index}: parameters {p} (expected {want_p}) or no time: {e}")
for k in range(4):
    lines = open(os.path.join(out, f"manifest-{k}.jsonl")).read().splitlines()
    got = sorted(json.loads(l)["index"] for l in lines)
    want = list(range(k * frames // 4, (k + 1) * frames // 4))
    if got != want:
        errors.append(f"task {k} listed {got}, expected its shard {want}")
for e in errors:
    print("manifest:", e, file=sys.stderr)
sys.exit(1 if errors else 0)
EOF

echo "PASS: $frames frames from 4 Slurm array tasks, each once, equal to the single-process sweep; manifests complete"
