#!/usr/bin/env bash
# The private cluster itself (tests/slurm/cluster.sh), without vkphong: a 4-task
# `sbatch --array=0-3` job whose tasks each write their SLURM_ARRAY_* variables.
# Exit 0 when all four ran with the right variables, 77 (skipped) when the daemons
# cannot run here, 1 otherwise.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=SCRIPTDIR/lib.sh
source "$here/lib.sh"
slurm_test_begin slurm-smoke

slurm_cluster_start

mkdir "$tmp/out"
# shellcheck disable=SC2016 # expanded by the task's shell, not here
timeout 120 sbatch --wait --quiet --array=0-3 --chdir="$tmp/out" --output="$tmp/out/task-%a.log" \
  --wrap 'echo "$SLURM_ARRAY_TASK_ID $SLURM_ARRAY_TASK_MIN $SLURM_ARRAY_TASK_COUNT" > "id-$SLURM_ARRAY_TASK_ID.txt"' ||
  fail "sbatch --wait failed or timed out (status $?)"

for i in 0 1 2 3; do
  got=$(cat "$tmp/out/id-$i.txt" 2>/dev/null || echo missing)
  [[ $got == "$i 0 4" ]] || fail "task $i wrote '$got', expected '$i 0 4'"
done
echo "PASS: 4 array tasks ran on the private cluster"
