#!/usr/bin/env bash
# `vkphong inspect --format gl` compiled and run (docs/cli.md, "inspect"): the generated C,
# compiled by CC with tests/glref/inspect_harness.c against OSMesa (warnings are errors),
# draws an image equal to `capture --samples 1` of the same scene and size, by the rule of
# the GL reference test (gl_reference_test.cpp: a channel may differ by 1/255, edge
# pixels may differ; here through `vkphong compare`, at most 0.2% of the pixels).
#
#   tests/glref/inspect_gl_test.sh VKPHONG CC HARNESS.c SCENE [--set NAME=VALUE]...
#
# Exit 0 pass, 1 fail.
set -euo pipefail

(($# >= 4)) || { echo "usage: $0 VKPHONG CC HARNESS.c SCENE [--set NAME=VALUE]..." >&2; exit 2; }
vkphong=$(realpath "${VKPHONG_TEST_BINARY:-$1}")  # VKPHONG_TEST_BINARY: another build
cc=$2
harness=$(realpath "$3")
scene=$(realpath "$4")
shift 4
width=160 height=120

tmp=$(mktemp -d "${TMPDIR:-/tmp}/vkphong-inspect-gl.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

"$vkphong" inspect "$scene" --format gl "$@" >scene.c || fail "inspect --format gl exited $?"
grep -q '^void vkphong_scene(void)$' scene.c || fail "no vkphong_scene in the output"
# shellcheck disable=SC2046  # pkg-config's words are separate flags
"$cc" -std=c99 -Wall -Wextra -Werror -o harness "$harness" scene.c \
  $(pkg-config --cflags --libs osmesa) -lpng ||
  { cat -n scene.c >&2; fail "the generated C does not compile against the harness"; }
./harness gl.png "$width" "$height" || fail "the harness exited $?"
"$vkphong" capture "$scene" -o vk.png --width "$width" --height "$height" --samples 1 "$@" ||
  fail "capture exited $?"
"$vkphong" compare gl.png vk.png --tolerance 1 --max-fraction 0.002 ||
  fail "the GL image differs from capture's"
echo "PASS: $(basename "$scene") $*: the compiled gl output draws capture's image"
