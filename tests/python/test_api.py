"""The rest of the contract: fresh arrays, outputs=, last_metadata, compare(), probe(),
inspect(), the scene's and renderer's attributes, docstrings. Each against the CLI where
the CLI has the same thing."""

import json
import pydoc
import re

import numpy as np
import pytest

from conftest import (DATA_DIR, SCENES, assert_same_image, cli, cli_capture, cli_options, json_equal,
                      png_text)

W, H = 64, 48
ROBOT = SCENES / "robot_arm.json"
ALL = ("color", "depth", "ids")


# ----------------------------------------------------------------------------- arrays

def test_arrays_are_fresh(vk, renderer_for):
    scene = vk.load(str(ROBOT))
    r = renderer_for(W, H)
    first = r.render(scene, outputs=ALL)
    kept = {k: v.copy() for k, v in first.items()}
    for key, array in first.items():
        assert array.flags.writeable, "%s is read-only" % key
        array[...] = 7  # scribble over every returned array
    second = r.render(scene, outputs=ALL)
    for key in ALL:
        assert not np.shares_memory(first[key], second[key]), "%s: two renders share memory" % key
        if key == "depth":
            assert second[key].tobytes() == kept[key].tobytes(), "depth changed after modifying the last result"
        else:
            assert_same_image(second[key], kept[key], "%s after modifying the last result" % key)
    # and the three arrays of one render do not overlap either
    assert not np.shares_memory(second["color"], second["depth"])
    assert not np.shares_memory(second["depth"], second["ids"])


def test_arrays_own_their_memory_after_the_renderer_is_gone(vk, tmp_path):
    scene = vk.load(str(ROBOT))
    r = vk.Renderer(W, H)
    arrays = r.render(scene, outputs=ALL)
    del r
    import gc
    gc.collect()
    expected = cli_capture(ROBOT, tmp_path, W, H, ids=True)
    assert_same_image(arrays["color"], expected["color"], "color after the Renderer was deleted")
    assert_same_image(arrays["ids"], expected["ids"], "ids after the Renderer was deleted")


@pytest.mark.parametrize("outputs", [("color",), ("depth",), ("ids",), ("color", "depth"), ("ids", "color"),
                                     ("depth", "ids"), ("depth", "ids", "color"), ["color", "ids"]])
def test_outputs_returns_exactly_the_asked_keys(vk, renderer_for, outputs):
    scene = vk.load(str(ROBOT))
    result = renderer_for(W, H).render(scene, outputs=outputs)
    assert isinstance(result, dict)
    assert set(result) == set(outputs)
    shapes = {"color": ((H, W, 4), np.uint8), "depth": ((H, W), np.float32), "ids": ((H, W), np.uint16)}
    for key in outputs:
        shape, dtype = shapes[key]
        assert result[key].shape == shape and result[key].dtype == dtype, (key, result[key].shape, result[key].dtype)
        assert result[key].flags.c_contiguous


def test_default_outputs_is_color(vk, renderer_for):
    result = renderer_for(W, H).render(vk.load(str(ROBOT)))
    assert set(result) == {"color"}


def test_color_unchanged_by_asking_depth_and_ids(vk, renderer_for):
    # docs/cli.md: the pass runs only when asked for, and the colour image does not depend on it
    scene = vk.load(str(ROBOT))
    r = renderer_for(W, H)
    alone = r.render(scene, set={"theta": 10})["color"]
    together = r.render(scene, set={"theta": 10}, outputs=ALL)["color"]
    assert_same_image(together, alone, "colour with depth and ids")


# ----------------------------------------------------------------------------- metadata

METADATA_CASES = {
    "default": (ROBOT, {}),
    "options": (ROBOT, {"set": {"theta": 42.5, "psi": -10}, "shading": "blinn", "interpolation": "flat",
                        "term": "specular", "color": "srgb"}),
    "animated": (SCENES / "robot_arm_animated.json", {"time": 2.75}),
    "model": (DATA_DIR / "gltf" / "hierarchy.gltf", {}),
}


@pytest.mark.parametrize("case", sorted(METADATA_CASES))
def test_last_metadata_equals_png_text(vk, renderer_for, tmp_path, case):
    path, options = METADATA_CASES[case]
    r = renderer_for(W, H)
    r.render(vk.load(str(path)), **options)
    metadata = r.last_metadata
    expected = png_text(cli_capture(path, tmp_path, W, H, **options)["png"])
    assert isinstance(metadata, dict)
    assert set(metadata) == set(expected), "keys %s, the PNG's %s" % (sorted(metadata), sorted(expected))
    for key in expected:
        if key != "vkphong.command":
            assert metadata[key] == expected[key], "%s: %r, the PNG has %r" % (key, metadata[key], expected[key])


def test_renderer_attributes(vk, tmp_path):
    r = vk.Renderer(W, H, samples=4)
    assert (r.width, r.height, r.samples) == (W, H, 4)
    text = png_text(cli_capture(ROBOT, tmp_path, W, H)["png"])
    assert r.device_name == text["vkphong.device"]
    assert r.driver == text["vkphong.driver"]


# ----------------------------------------------------------------------------- compare

def cli_compare(a, b, tolerance=None, max_fraction=None):
    args = ["compare", a, b]
    if tolerance is not None:
        args += ["--tolerance", tolerance]
    if max_fraction is not None:
        args += ["--max-fraction", max_fraction]
    proc = cli(*args, check=False)
    text = proc.stdout.decode() + proc.stderr  # the summary: stdout when they agree, stderr when not
    m = re.search(r"(\d+) of (\d+) pixels \(fraction ([0-9.e+-]+)\) differ by more than \d+, at most [0-9.e+-]+ "
                  r"allowed; mean difference ([0-9.]+), max difference (\d+)", text)
    assert m, text
    return proc.returncode, {"over_tolerance": int(m.group(1)), "pixels": int(m.group(2)),
                             "fraction": float(m.group(3)), "mean_difference": float(m.group(4)),
                             "max_difference": int(m.group(5))}


@pytest.mark.parametrize("tolerance,max_fraction", [(0, 0.0), (10, 0.0), (10, 0.05), (200, 0.0), (0, 1.0)])
def test_compare_agrees_with_cli(vk, renderer_for, tmp_path, tolerance, max_fraction):
    a = cli_capture(ROBOT, tmp_path, W, H, name="a.png")
    b = cli_capture(ROBOT, tmp_path, W, H, name="b.png", set={"theta": 35})
    status, numbers = cli_compare(a["png"], b["png"], tolerance, max_fraction)
    assert status in (0, 3)
    # the rule itself, computed here: a pixel is over when any channel differs by more than T
    diff = np.abs(a["color"].astype(np.int32) - b["color"].astype(np.int32))
    over = int(np.sum(np.any(diff > tolerance, axis=-1)))
    assert numbers["over_tolerance"] == over and numbers["pixels"] == W * H
    assert over > 0 or tolerance >= 200, "the pair must differ for this test to mean anything"
    for first, second in ((a["color"], b["color"]), (str(a["png"]), str(b["png"]))):  # arrays and PNG paths
        c = vk.compare(first, second, tolerance=tolerance, max_fraction=max_fraction)
        assert c["agree"] is (status == 0), (c, status)
        assert c["pixels"] == numbers["pixels"]
        assert c["over_tolerance"] == numbers["over_tolerance"]
        assert c["fraction"] == pytest.approx(over / (W * H), rel=1e-9)
        assert c["fraction"] == pytest.approx(numbers["fraction"], rel=1e-5)
        assert c["mean_difference"] == pytest.approx(numbers["mean_difference"], abs=5e-5)
        assert c["max_difference"] == numbers["max_difference"] == int(diff.max())


def test_compare_identical(vk, renderer_for):
    a = renderer_for(W, H).render(vk.load(str(ROBOT)))["color"]
    c = vk.compare(a, a.copy())
    assert c["agree"] is True and c["over_tolerance"] == 0 and c["max_difference"] == 0
    assert c["fraction"] == 0 and c["mean_difference"] == 0


def test_compare_default_rule_one_channel_one_step(vk):
    # T = 0, F = 0: one channel of one pixel off by one is a disagreement
    a = np.zeros((8, 8, 4), np.uint8)
    b = a.copy()
    b[3, 5, 2] = 1
    c = vk.compare(a, b)
    assert c["agree"] is False and c["over_tolerance"] == 1 and c["pixels"] == 64
    assert c["fraction"] == pytest.approx(1 / 64) and c["max_difference"] == 1
    assert vk.compare(a, b, tolerance=1)["agree"] is True
    assert vk.compare(a, b, max_fraction=1 / 64)["agree"] is True
    assert vk.compare(a, b, max_fraction=0.5 / 64)["agree"] is False


# ----------------------------------------------------------------------------- probe

PROBE_CASES = {
    "robot_pixels": (ROBOT, W, H, 1, [(0, 0), (30, 38), (34, 32), (28, 24), (28, 14)], {}),
    "gallery_phong": (SCENES / "phong_gallery.json", 96, 64, 1, [(48, 5), (8, 32), (50, 32), (74, 32)],
                      {"shading": "phong", "interpolation": "flat"}),
    "gallery_term": (SCENES / "phong_gallery.json", 96, 64, 1, [(25, 32), (50, 32)], {"shading": "blinn", "term": "specular"}),
    "falloff_camera": (SCENES / "point_falloff.json", 96, 64, 1, [(40, 40), (10, 50)],
                       {"camera": {"eye": (2.0, 6.0, 9.0)}, "set": None}),
    "samples_4": (ROBOT, W, H, 4, [(0, 0), (34, 32), (27, 15)], {"set": {"theta": 70}}),
    "model_srgb": (DATA_DIR / "gltf" / "hierarchy.gltf", W, H, 1, [(W // 2, H // 2)], {}),
}


@pytest.mark.parametrize("case", sorted(PROBE_CASES))
def test_probe_equals_cli_probe(vk, renderer_for, case):
    path, width, height, samples, pixels, options = PROBE_CASES[case]
    options = {k: v for k, v in options.items() if v is not None}
    r = renderer_for(width, height, samples)
    scene = vk.load(str(path))
    cli_opts = dict(options)
    if samples != 1:
        cli_opts["samples"] = samples
    r.render(scene, **options)
    for x, y in pixels:
        got = r.probe(x, y)
        proc = cli("probe", path, "--pixel", "%d,%d" % (x, y), "--width", width, "--height", height,
                   "--format", "json", *cli_options(**cli_opts))
        expected = json.loads(proc.stdout)
        json_equal(got, expected, "probe(%d, %d)" % (x, y))


def test_probe_docs_example(vk, renderer_for):
    # docs/cli.md's worked example: the robot arm's lower arm at 640x360, pixel 290,100:
    # rgba8 171, 134, 39; N = (sin 30, 0, cos 30); diffuse kd Ld L.N = (0.9, 0.7, 0.2) x 0.8 x 0.828
    r = renderer_for(640, 360)
    r.render(vk.load(str(ROBOT)))
    got = r.probe(290, 100)
    expected = json.loads(cli("probe", ROBOT, "--pixel", "290,100", "--width", 640, "--height", 360,
                              "--format", "json").stdout)
    json_equal(got, expected, "probe(290, 100)")
    assert list(got["rgba8"]) == [171, 134, 39, 255] and got["draw"]["node"] == "world/base/upper_arm/lower_arm"
    assert got["normal"] == pytest.approx([0.5, 0.0, 3 ** 0.5 / 2], abs=1e-6)
    assert got["terms"]["diffuse"][0] == pytest.approx([0.9 * 0.8 * 0.8279958, 0.7 * 0.8 * 0.8279958,
                                                        0.2 * 0.8 * 0.8279958], rel=1e-5)


def test_probe_rgba8_is_the_rendered_pixel(vk, renderer_for):
    scene = vk.load(str(ROBOT))
    r = renderer_for(W, H)
    image = r.render(scene, set={"phi": 45})["color"]
    for x, y in ((5, 5), (W // 2, H // 2), (40, 12)):
        assert list(r.probe(x, y)["rgba8"]) == image[y, x].tolist()


def test_probe_follows_the_last_render(vk, renderer_for):
    scene = vk.load(str(ROBOT))
    r = renderer_for(W, H)
    a = r.render(scene, set={"theta": -150})["color"]
    r.render(scene, set={"theta": 150})
    b = r.render(scene, set={"theta": -150})["color"]
    assert_same_image(a, b)
    x, y = W // 2, H // 3
    assert list(r.probe(x, y)["rgba8"]) == b[y, x].tolist()


# ----------------------------------------------------------------------------- inspect

INSPECT_CASES = {name: (SCENES / name, {}, []) for name in
                 ("robot_arm.json", "human_figure.json", "connecting_primitives.json", "robot_arm_lamp.json",
                  "phong_gallery.json", "point_falloff.json")}
INSPECT_CASES.update({
    "robot_arm_set": (ROBOT, {"set": {"theta": 12.5, "h2": 3.25}}, ["--set", "theta=12.5", "--set", "h2=3.25"]),
    "animated_time": (SCENES / "robot_arm_animated.json", {"time": 5.5}, ["--time", "5.5"]),
    "gltf_hierarchy": (DATA_DIR / "gltf" / "hierarchy.gltf", {}, []),
    "gltf_animation_1": (DATA_DIR / "gltf" / "animated.gltf", {"animation": 1, "time": 0.5},
                         ["--animation", "1", "--time", "0.5"]),
    "obj_two_materials": (DATA_DIR / "obj" / "two_materials.obj", {}, []),
})


@pytest.mark.parametrize("case", sorted(INSPECT_CASES))
def test_inspect_equals_cli_inspect(vk, case):
    path, kwargs, args = INSPECT_CASES[case]
    expected = json.loads(cli("inspect", path, "--format", "json", *args).stdout)
    got = vk.load(str(path)).inspect(**kwargs)
    json_equal(got, expected, "inspect(%s)" % case)


def test_inspect_does_not_change_the_scene(vk, renderer_for, tmp_path):
    scene = vk.load(str(ROBOT))
    scene.inspect(set={"theta": 99})
    assert_same_image(renderer_for(W, H).render(scene)["color"], cli_capture(ROBOT, tmp_path, W, H)["color"])


# ----------------------------------------------------------------------------- the scene object

def test_scene_attributes_robot_arm(vk):
    scene = vk.load(str(ROBOT))
    data = json.loads(ROBOT.read_text())
    assert scene.path == str(ROBOT)
    f32 = lambda v: None if v is None else np.float32(v)  # noqa: E731  the scene holds float32
    params = [(p.name, f32(p.value), f32(p.min), f32(p.max)) for p in scene.parameters]
    assert params == [(name, f32(p["value"]), f32(p["min"]), f32(p["max"]))
                      for name, p in data["parameters"].items()]
    cam = scene.camera
    assert tuple(cam["eye"]) == (6, 5, 9) and tuple(cam["center"]) == (0, 2, 0) and tuple(cam["up"]) == (0, 1, 0)
    assert cam["fovy"] == 40 and cam["near"] == pytest.approx(0.1) and cam["far"] == 100
    assert cam["projection"] == "perspective" and cam["ortho"] is None and cam["fit"] is False
    assert scene.animations == []


def test_scene_parameters_without_range(vk, tmp_path):
    from conftest import write_scene, box_scene
    data = box_scene([{"name": "b", "center": (0, 0, 0)}])
    data["parameters"] = {"free": {"value": 2.5}, "low": {"value": 1, "min": 0}}
    data["root"]["children"][0]["transform"] = [{"translate": ["free", "low", 0]}]
    scene = vk.load(str(write_scene(tmp_path, "p.json", data)))
    assert [(p.name, p.value, p.min, p.max) for p in scene.parameters] == [("free", 2.5, None, None),
                                                                         ("low", 1.0, 0.0, None)]


def test_scene_orthographic_camera(vk, tmp_path):
    from conftest import write_scene, box_scene
    data = box_scene([{"name": "b", "center": (0, 0, 0)}],
                     camera={"eye": [0, 0, 10], "center": [0, 0, 0], "up": [0, 1, 0],
                             "projection": "orthographic", "height": 6, "near": 1, "far": 30})
    cam = vk.load(str(write_scene(tmp_path, "o.json", data))).camera
    assert cam["projection"] == "orthographic" and cam["ortho"] == 6 and cam["near"] == 1 and cam["far"] == 30


def test_scene_animations(vk):
    anims = vk.load(str(SCENES / "robot_arm_animated.json")).animations
    assert len(anims) == 1 and anims[0]["duration"] == 8 and anims[0]["loop"] is True
    # animated.gltf (tests/data/gltf/README.md): Spin with keys at t = 0, 1, 2, Bounce over 2 s
    model = vk.load(str(DATA_DIR / "gltf" / "animated.gltf")).animations
    assert [a["name"] for a in model] == ["Spin", "Bounce"]
    assert [a["duration"] for a in model] == [2.0, 2.0]


# ----------------------------------------------------------------------------- docstrings

def doc_body(obj, name):
    """The docstring without the signature lines pybind11 writes on its own (`render(self: ...,
    scene: ...) -> dict`), which name every keyword whether or not anyone wrote a word."""
    short = name.split(".")[-1]
    lines = [line for line in (obj.__doc__ or "").splitlines()
             if not re.match(r"^\s*(\d+\. )?%s\(.*\)( -> .*)?\s*$" % re.escape(short), line)
             and line.strip() != "Overloaded function."]
    return "\n".join(lines).strip()


@pytest.mark.parametrize("name", ["Renderer.render", "Renderer.frames", "Renderer.probe", "Renderer", "load",
                                  "compare"])
def test_docstrings(vk, name):
    obj = vk
    for part in name.split("."):
        obj = getattr(obj, part)
    body = doc_body(obj, name)
    assert len(body) > 40, "%s has no docstring beyond its signature: %r" % (name, obj.__doc__)
    first = body.splitlines()[0].strip()
    assert first in pydoc.render_doc(obj), "help() does not show %s's docstring" % name


def test_render_docstring_describes_outputs(vk):
    body = doc_body(vk.Renderer.render, "Renderer.render")
    for word in ("outputs", "color", "depth", "ids"):
        assert re.search(r"\b%s\b" % word, body), "Renderer.render's docstring does not mention %s" % word
