# shellcheck shell=bash
# Sourced by the Slurm tests (bash, set -euo pipefail): slurm_test_begin NAME makes the
# temporary folder $tmp, removed on any exit, with the private cluster's folder
# $tmp/cluster, whose daemons the EXIT trap stops; on a failure (a status other than 0
# and 77) the trap prints the daemons' logs and every file matching $tmp/out/task-*.log.
# slurm_cluster_start starts the cluster (exit 77 when it cannot run here) and exports
# SLURM_CONF for sbatch and sinfo.

slurm_lib_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

slurm_test_begin() {
  tmp=$(mktemp -d "${TMPDIR:-/tmp}/vkphong-$1.XXXXXX")
  chmod 0711 "$tmp"  # munged's socket must be reachable through every directory above it
  trap slurm_test_end EXIT
  trap 'exit 143' TERM
  trap 'exit 130' INT
}

slurm_test_end() {
  local status=$? f
  "$slurm_lib_dir/cluster.sh" finish "$tmp/cluster" "$status" || true
  if ((status != 0 && status != 77)); then
    for f in "$tmp"/out/task-*.log; do
      if [[ -f $f ]]; then echo "----- $f" >&2; cat "$f" >&2; fi
    done
  fi
  rm -rf "$tmp"
  exit "$status"
}

slurm_cluster_start() {
  "$slurm_lib_dir/cluster.sh" start "$tmp/cluster"
  export SLURM_CONF=$tmp/cluster/etc/slurm.conf
}

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
