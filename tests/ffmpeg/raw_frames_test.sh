#!/usr/bin/env bash
# `capture -o -` against a tool nobody here wrote (docs/cli.md, "Additions"): a 5-frame sweep
# as raw RGBA8 on stdout is exactly 5*64*48*4 bytes; ffmpeg reads it as rawvideo and
# gives back 5 frames, frame k equal in pixels to the single `capture --set theta=V_k`
# and byte for byte to the input; and the documented command
#   vkphong capture ... -o - | ffmpeg -f rawvideo -pix_fmt rgba -s WxH -r F -i - out.mp4
# makes an mp4 that ffprobe reports as 5 frames of 64x48.
#
#   tests/ffmpeg/raw_frames_test.sh VKPHONG SCENE
#
# Exit 0 pass, 1 fail, 77 skipped: ffmpeg or ffprobe is not installed.
set -euo pipefail

(($# == 2)) || { echo "usage: $0 VKPHONG SCENE" >&2; exit 2; }
vkphong=$(realpath "${VKPHONG_TEST_BINARY:-$1}")  # VKPHONG_TEST_BINARY: another build
scene=$(realpath "$2")
for tool in ffmpeg ffprobe; do
  command -v "$tool" >/dev/null || { echo "SKIP: $tool is not installed (scripts/install-deps.sh)" >&2; exit 77; }
done

width=64 height=48 count=5
thetas=(0 22.5 45 67.5 90)  # --sweep theta=0:90:5: evenly spaced, both ends included
size=(--width "$width" --height "$height")

tmp=$(mktemp -d "${TMPDIR:-/tmp}/vkphong-ffmpeg.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

timeout 120 "$vkphong" capture "$scene" --sweep theta=0:90:$count "${size[@]}" -o - >frames.rgba ||
  fail "capture -o - failed (status $?)"
bytes=$(stat -c %s frames.rgba)
((bytes == count * width * height * 4)) ||
  fail "-o - wrote $bytes bytes, expected $count*$width*$height*4 = $((count * width * height * 4))"

# ffmpeg decodes the stream: 5 frames, frame k (ffmpeg numbers from 1) = the single capture.
ffmpeg -v error -nostdin -f rawvideo -pix_fmt rgba -s "${width}x$height" -r 24 -i frames.rgba \
  -f image2 -pix_fmt rgba decoded-%d.png || fail "ffmpeg could not decode the raw frames"
decoded=$(find . -name 'decoded-*.png' | wc -l)
((decoded == count)) || fail "ffmpeg decoded $decoded frames, expected $count"
for ((k = 0; k < count; k++)); do
  timeout 60 "$vkphong" capture "$scene" --set "theta=${thetas[k]}" "${size[@]}" --no-metadata \
    -o "single-$k.png" || fail "single capture theta=${thetas[k]} failed"
  said=$("$vkphong" compare "decoded-$((k + 1)).png" "single-$k.png" 2>&1) ||
    fail "frame $k as ffmpeg decoded it differs from capture --set theta=${thetas[k]}: $said"
done

# Through ffmpeg's rawvideo demuxer and muxer unchanged: the same bytes.
ffmpeg -v error -nostdin -f rawvideo -pix_fmt rgba -s "${width}x$height" -r 24 -i frames.rgba \
  -f rawvideo -pix_fmt rgba again.rgba || fail "ffmpeg rawvideo round trip failed"
cmp frames.rgba again.rgba || fail "ffmpeg's rawvideo output differs from its input"

# The documented command, piped; libx264 where Debian's ffmpeg has it, else mpeg4.
codec=()
encoders=$(ffmpeg -v error -hide_banner -encoders)
[[ $encoders == *" libx264 "* ]] || codec=(-c:v mpeg4)
set +o pipefail
timeout 120 "$vkphong" capture "$scene" --sweep theta=0:90:$count "${size[@]}" -o - |
  ffmpeg -v error -nostdin -f rawvideo -pix_fmt rgba -s "${width}x$height" -r 24 -i - "${codec[@]}" out.mp4
statuses=("${PIPESTATUS[@]}")
set -o pipefail
((statuses[0] == 0 && statuses[1] == 0)) || fail "capture -o - | ffmpeg ... out.mp4 failed (statuses ${statuses[*]})"
probe=$(ffprobe -v error -count_frames -select_streams v:0 \
  -show_entries stream=codec_name,width,height,nb_read_frames -of csv=p=0 out.mp4)
IFS=, read -r codec_name w h n <<<"$probe"
[[ $w == "$width" && $h == "$height" && $n == "$count" ]] ||
  fail "ffprobe reports $probe for out.mp4 (codec,width,height,frames), expected ${width}x$height, $count frames"

echo "PASS: $count raw frames, $bytes bytes; ffmpeg decodes them equal to single captures; out.mp4 ($codec_name) is $count frames of ${width}x$height"
