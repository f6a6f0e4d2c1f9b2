"""Renderer.frames equals the CLI batch frame for frame; shards cover every frame once.

The CLI side writes raw RGBA frames on stdout (`-o -`) and a manifest (index, parameters,
time per frame). Every frame the iterator yields is kept until the end: frames() is
pipelined (the next frame renders while Python holds this one), so a yielded array that a
later frame overwrote would show here as a mismatch.
"""

import json
import math

import numpy as np
import pytest

from conftest import (SCENES, assert_same_image, cli, cli_batch_raw, decode_grey16, decode_rgba, png_text,
                      read_manifest)

W, H = 64, 48
ROBOT = SCENES / "robot_arm.json"
ANIMATED = SCENES / "robot_arm_animated.json"

SWEEP = {"theta": (-60.0, 90.0, 3), "phi": (10.0, -35.0, 2)}   # 6 frames, phi fastest
SWEEP_ARGS = ["--sweep", "theta=-60:90:3", "--sweep", "phi=10:-35:2"]


def sweep_values():
    """The CLI's frame order: the product of the sweeps, the last varying fastest, each COUNT
    values evenly spaced from START to STOP inclusive."""
    out = [{}]
    for name, (start, stop, count) in SWEEP.items():
        step = [start + k * (stop - start) / (count - 1) if count > 1 else start for k in range(count)]
        out = [dict(v, **{name: s}) for v in out for s in step]
    return out


def collect(iterator):
    frames = []
    for index, values, arrays in iterator:
        frames.append((index, dict(values), arrays))
    return frames


def assert_values(actual, expected, what, time=0.0):
    """values holds what the frame sets. The module also reports the frame's "time" when the
    frame sets none (0.0: a sweep, or a params line without "time"); that extra key is
    accepted, but only with the frame's time (reported to the lead as a reading of the
    contract's "the values the frame sets")."""
    expected = dict(expected)
    if "time" in actual and "time" not in expected:
        expected["time"] = time
    assert set(actual) == set(expected), "%s: values keys %s, expected %s" % (what, sorted(actual), sorted(expected))
    for key in expected:
        assert actual[key] == pytest.approx(expected[key], rel=1e-6, abs=1e-6), (
            "%s: %s = %r, expected %r" % (what, key, actual[key], expected[key]))


def test_sweep_two_parameters(vk, renderer_for, tmp_path):
    scene = vk.load(str(ROBOT))
    r = renderer_for(W, H)
    frames = collect(r.frames(scene, sweep=SWEEP))
    manifest = tmp_path / "m.jsonl"
    expected = cli_batch_raw(ROBOT, W, H, SWEEP_ARGS, manifest=manifest)
    lines = read_manifest(manifest)
    assert len(expected) == 6 and len(lines) == 6
    assert [f[0] for f in frames] == list(range(6)), "indices %s" % [f[0] for f in frames]
    for (index, values, arrays), image, line, want in zip(frames, expected, lines, sweep_values()):
        assert set(arrays) == {"color"}
        assert_same_image(arrays["color"], image, "sweep frame %d" % index)
        assert_values(values, want, "sweep frame %d" % index)
        assert line["index"] == index
        for name in SWEEP:  # and the values the CLI used, as its manifest reports them
            assert np.float32(values[name]) == np.float32(line["parameters"][name]), (index, name, values, line)


def test_sweep_with_render_options(vk, renderer_for, tmp_path):
    # Every render() keyword applies to each frame: camera, shading, interpolation, set.
    scene = vk.load(str(ROBOT))
    r = renderer_for(W, H)
    options = dict(set={"h2": 2.75}, camera={"eye": (-5.0, 6.0, 7.5), "fovy": 48.0},
                   shading="blinn", interpolation="gouraud")
    frames = collect(r.frames(scene, sweep={"psi": (-100.0, 40.0, 4)}, **options))
    expected = cli_batch_raw(ROBOT, W, H, ["--sweep", "psi=-100:40:4"], **options)
    assert len(frames) == len(expected) == 4
    for (index, values, arrays), image in zip(frames, expected):
        assert_same_image(arrays["color"], image, "frame %d" % index)
    assert [f[1]["psi"] for f in frames] == pytest.approx([-100.0, -100.0 + 140 / 3, -100.0 + 280 / 3, 40.0])


def test_sweep_one_count(vk, renderer_for):
    # COUNT 1 is START alone.
    scene = vk.load(str(ROBOT))
    frames = collect(renderer_for(W, H).frames(scene, sweep={"theta": (15.0, 99.0, 1)}))
    expected = cli_batch_raw(ROBOT, W, H, ["--sweep", "theta=15:99:1"])
    assert len(frames) == 1
    assert_values(frames[0][1], {"theta": 15.0}, "count 1")
    assert_same_image(frames[0][2]["color"], expected[0])


def test_animation_frames(vk, renderer_for, tmp_path):
    # frames=(2, 6) at 10 fps: frames 2..6 inclusive, numbered 0..4, at t = 0.2 .. 0.6.
    scene = vk.load(str(ANIMATED))
    frames = collect(renderer_for(W, H).frames(scene, frames=(2, 6), fps=10.0))
    manifest = tmp_path / "m.jsonl"
    expected = cli_batch_raw(ANIMATED, W, H, ["--frames", "2:6", "--fps", "10"], manifest=manifest)
    lines = read_manifest(manifest)
    assert len(frames) == len(expected) == 5
    for k, ((index, values, arrays), image, line) in enumerate(zip(frames, expected, lines)):
        assert index == k
        assert_values(values, {"time": (2 + k) / 10.0}, "frame %d" % k)
        assert values["time"] == pytest.approx(line["time"], abs=1e-6)
        assert_same_image(arrays["color"], image, "animation frame %d" % k)
    # the frames differ (the arm moves), so equality above is not of five copies of one image
    assert not np.array_equal(frames[0][2]["color"], frames[-1][2]["color"])


def test_animation_frames_default_fps(vk, renderer_for):
    scene = vk.load(str(ANIMATED))
    frames = collect(renderer_for(W, H).frames(scene, frames=(0, 2)))
    expected = cli_batch_raw(ANIMATED, W, H, ["--frames", "0:2"])
    assert len(frames) == len(expected) == 3
    for k, ((index, values, arrays), image) in enumerate(zip(frames, expected)):
        assert_values(values, {"time": k / 24.0}, "frame %d" % k)
        assert_same_image(arrays["color"], image, "frame %d" % k)


PARAMS = [{"theta": 10}, {"theta": -20.5, "phi": 45}, {"psi": 12.0, "time": 0.5},
          {"time": 3.75}, {"h1": 2.5, "h3": 0.8, "time": 7.0}]


def test_params_list_equals_params_file(vk, renderer_for, tmp_path):
    jsonl = tmp_path / "params.jsonl"
    jsonl.write_text("".join(json.dumps(p) + "\n" for p in PARAMS))
    scene = vk.load(str(ANIMATED))
    frames = collect(renderer_for(W, H).frames(scene, params=PARAMS))
    manifest = tmp_path / "m.jsonl"
    expected = cli_batch_raw(ANIMATED, W, H, ["--params", jsonl], manifest=manifest)
    lines = read_manifest(manifest)
    assert len(frames) == len(expected) == len(PARAMS)
    for k, ((index, values, arrays), image, line) in enumerate(zip(frames, expected, lines)):
        assert index == k
        assert_values(values, PARAMS[k], "params frame %d" % k)
        assert_same_image(arrays["color"], image, "params frame %d" % k)
        for name, value in PARAMS[k].items():
            cli_value = line["time"] if name == "time" else line["parameters"][name]
            assert np.float32(cli_value) == np.float32(value)


def shard_range(i, n, total):
    return list(range(math.floor(i * total / n), math.floor((i + 1) * total / n)))


@pytest.mark.parametrize("n", [1, 2, 4, 7])
def test_shards_cover_every_frame_once(vk, renderer_for, n):
    # 6 frames in n shards (7 > 6: some shards are empty); together exactly the whole batch.
    scene = vk.load(str(ROBOT))
    r = renderer_for(W, H)
    whole = collect(r.frames(scene, sweep=SWEEP))
    assert len(whole) == 6
    seen = []
    for i in range(n):
        shard = collect(r.frames(scene, sweep=SWEEP, shard=(i, n)))
        indices = [f[0] for f in shard]
        assert indices == shard_range(i, n, 6), "shard (%d, %d): %s" % (i, n, indices)
        for index, values, arrays in shard:
            assert_same_image(arrays["color"], whole[index][2]["color"], "shard (%d, %d) frame %d" % (i, n, index))
            assert_values(values, whole[index][1], "shard (%d, %d) frame %d" % (i, n, index))
        seen += indices
    assert sorted(seen) == list(range(6)) and len(seen) == len(set(seen)), seen


def test_shard_equals_cli_shard(vk, renderer_for, tmp_path):
    scene = vk.load(str(ANIMATED))
    frames = collect(renderer_for(W, H).frames(scene, frames=(0, 9), fps=4.0, shard=(2, 3)))
    manifest = tmp_path / "m.jsonl"
    expected = cli_batch_raw(ANIMATED, W, H, ["--frames", "0:9", "--fps", "4", "--shard", "2/3"],
                             manifest=manifest)
    lines = read_manifest(manifest)
    assert [f[0] for f in frames] == [line["index"] for line in lines] == shard_range(2, 3, 10)
    for (index, values, arrays), image in zip(frames, expected):
        assert_values(values, {"time": index / 4.0}, "frame %d" % index)
        assert_same_image(arrays["color"], image, "shard frame %d" % index)


def test_frames_with_depth_and_ids_equal_cli_batch(vk, renderer_for, tmp_path):
    scene = vk.load(str(ROBOT))
    r = renderer_for(W, H)
    frames = collect(r.frames(scene, sweep={"theta": (0.0, 120.0, 3)}, outputs=("color", "depth", "ids")))
    cli_out = tmp_path / "f%02d.png"
    cli("capture", ROBOT, "-o", cli_out, "--width", W, "--height", H, "--sweep", "theta=0:120:3",
        "--output-depth", tmp_path / "d%02d.png", "--output-ids", tmp_path / "i%02d.png")
    assert len(frames) == 3
    for index, values, arrays in frames:
        assert set(arrays) == {"color", "depth", "ids"}
        assert_same_image(arrays["color"], decode_rgba(tmp_path / ("f%02d.png" % index)), "color %d" % index)
        assert_same_image(arrays["ids"], decode_grey16(tmp_path / ("i%02d.png" % index)), "ids %d" % index)
        dpng = tmp_path / ("d%02d.png" % index)
        raw, text = decode_grey16(dpng), png_text(dpng)
        near, far = float(text["vkphong.near"]), float(text["vkphong.far"])
        depth = arrays["depth"]
        assert depth.dtype == np.float32 and depth.shape == (H, W)
        assert np.array_equal(np.isnan(depth), raw == 65535), "frame %d: NaN where the CLI has background" % index
        drawn = raw < 65535
        z = near + raw[drawn].astype(np.float64) * (far - near) / 65535
        step = (far - near) / 65535
        worst = np.max(np.abs(depth[drawn] - z))
        assert worst <= 0.5 * step + 1e-6 * far, "frame %d: depth off by %g (half a step %g)" % (index, worst, step / 2)


def test_held_frames_stay_intact(vk, renderer_for):
    # Hold every yielded dict while iterating, modify none; then compare each with a fresh
    # single render of the same values: the pipeline must not reuse a yielded array.
    scene = vk.load(str(ROBOT))
    r = renderer_for(W, H)
    frames = collect(r.frames(scene, sweep={"theta": (-90.0, 90.0, 5)}))
    arrays = [f[2]["color"] for f in frames]
    for a in range(len(arrays)):
        for b in range(a + 1, len(arrays)):
            assert not np.shares_memory(arrays[a], arrays[b]), "frames %d and %d share memory" % (a, b)
    for index, values, got in frames:
        single = r.render(scene, set={k: v for k, v in values.items() if k != "time"},
                          time=values.get("time", 0.0))
        assert_same_image(got["color"], single["color"], "held frame %d vs render(set=%s)" % (index, values))
