"""Fixtures and helpers for the vkphong Python module's tests.

ctest runs each test function in its own process (tests/python/CMakeLists.txt) with
PYTHONPATH=<build>/python, VKPHONG_BINARY, VKPHONG_SOURCE_DIR, VKPHONG_TEST_DATA_DIR,
VKPHONG_VALIDATION=1 and lavapipe. Run by hand:

    VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json XDG_RUNTIME_DIR=/tmp/xdg \
    LP_NUM_THREADS=2 PYTHONPATH=build/python /usr/bin/python3 -m pytest -q tests/python

The reference is always the command line, `vkphong` run as a process. Its PNGs are decoded
by ffmpeg (`-f rawvideo -pix_fmt rgba` or `gray16le`), never by the module under test;
only the PNG's chunk structure (the IHDR size and the tEXt chunks) is read here with
struct, which decodes no pixels.
"""

import json
import math
import os
import struct
import subprocess
from pathlib import Path

import numpy as np
import pytest

SOURCE_DIR = Path(os.environ.get("VKPHONG_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BINARY = Path(os.environ.get("VKPHONG_BINARY", SOURCE_DIR / "build" / "vkphong"))
DATA_DIR = Path(os.environ.get("VKPHONG_TEST_DATA_DIR", SOURCE_DIR / "tests" / "data"))
SCENES = SOURCE_DIR / "assets" / "scenes"
SHADERS = SOURCE_DIR / "shaders"
# Debian's assimp-testmodels (installed by scripts/install-deps.sh): third-party models.
ASSIMP_MODELS = Path("/usr/share/assimp/models")

ERROR_PREFIX = "vkphong: error: "


# ----------------------------------------------------------------------------- the CLI

class CliFailure(AssertionError):
    pass


def cli(*args, check=True, stdin=None):
    """Runs the vkphong executable; returns the CompletedProcess (stdout bytes, stderr str)."""
    argv = [str(BINARY)] + [str(a) for a in args]
    proc = subprocess.run(argv, stdin=stdin, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stderr = proc.stderr.decode("utf-8", "replace")
    if check and proc.returncode != 0:
        raise CliFailure("%s exited %d:\n%s" % (" ".join(argv), proc.returncode, proc.stderr))
    return proc


def cli_error_message(proc):
    """The text the CLI printed after "vkphong: error: " (all of it: a shader's message may
    run over several lines), without the trailing newline."""
    err = proc.stderr
    start = err.find(ERROR_PREFIX)
    assert start >= 0, "no %r on stderr:\n%s" % (ERROR_PREFIX, err)
    return err[start + len(ERROR_PREFIX):].rstrip("\n")


def _number(v):
    """A number as the CLI reads it back to the same double."""
    if isinstance(v, bool):
        raise TypeError(v)
    if isinstance(v, int):
        return str(v)
    return repr(float(v))


def _vector(v):
    return ",".join(_number(c) for c in v)


def cli_options(set=None, time=None, camera=None, fit=False, shading=None, interpolation=None,
                term=None, vert=None, frag=None, color=None, samples=None, animation=None,
                gltf_camera=None):
    """The `vkphong capture` options for the same keywords as Renderer.render (and load's
    animation/gltf_camera, and Renderer's samples)."""
    args = []
    for name, value in (set or {}).items():
        args += ["--set", "%s=%s" % (name, _number(value))]
    if time is not None:
        args += ["--time", _number(time)]
    if animation is not None:
        args += ["--animation", str(animation)]
    if gltf_camera is not None:
        args += ["--gltf-camera", str(gltf_camera)]
    for key, value in (camera or {}).items():
        if key in ("eye", "center", "up"):
            args += ["--" + key, _vector(value)]
        elif key in ("fovy", "ortho"):
            args += ["--" + key, _number(value)]
        else:
            raise KeyError("camera key %r has no CLI option here" % key)
    if fit:
        args += ["--fit"]
    for option, value in (("--shading", shading), ("--interpolation", interpolation),
                          ("--term", term), ("--vert", vert), ("--frag", frag),
                          ("--color", color), ("--samples", samples)):
        if value is not None:
            args += [option, str(value)]
    return args


def png_size(path):
    """(width, height) from a PNG's IHDR chunk."""
    data = Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "%s is not a PNG" % path
    length, kind = struct.unpack(">I4s", data[8:16])
    assert kind == b"IHDR"
    width, height = struct.unpack(">II", data[16:24])
    return width, height


def png_text(path):
    """The tEXt chunks of a PNG as a dict (latin-1, as PNG defines them)."""
    data, pos, text = Path(path).read_bytes(), 8, {}
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"tEXt":
            key, value = body.split(b"\0", 1)
            text[key.decode("latin-1")] = value.decode("latin-1")
    return text


def ffmpeg_decode(path, pix_fmt):
    """A PNG's pixels decoded by ffmpeg: bytes, top row first."""
    proc = subprocess.run(["ffmpeg", "-nostdin", "-v", "error", "-i", str(path), "-f", "rawvideo",
                           "-pix_fmt", pix_fmt, "-"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert proc.returncode == 0, "ffmpeg failed on %s: %s" % (path, proc.stderr.decode())
    return proc.stdout


def decode_rgba(path):
    """An 8-bit RGBA PNG as an (H, W, 4) uint8 array (ffmpeg)."""
    width, height = png_size(path)
    raw = ffmpeg_decode(path, "rgba")
    assert len(raw) == width * height * 4, "ffmpeg gave %d bytes for %dx%d" % (len(raw), width, height)
    return np.frombuffer(raw, dtype=np.uint8).reshape(height, width, 4).copy()


def decode_grey16(path):
    """A 16-bit grey PNG (depth or ids) as an (H, W) uint16 array (ffmpeg, gray16le)."""
    width, height = png_size(path)
    raw = ffmpeg_decode(path, "gray16le")
    assert len(raw) == width * height * 2
    return np.frombuffer(raw, dtype="<u2").reshape(height, width).astype(np.uint16)


def cli_capture(scene, out_dir, width, height, name="cli.png", depth=False, ids=False, extra=(),
                **options):
    """`vkphong capture SCENE -o OUT` with the options of cli_options(**options); returns a dict
    like render's: "color" (H, W, 4) uint8, and "depth" (H, W) float32 (NaN background) and
    "ids" (H, W) uint16 when asked, plus "png", "depth_png", "ids_png", "legend" (parsed),
    "stderr"."""
    out_dir = Path(out_dir)
    out = out_dir / name
    args = ["capture", scene, "-o", out, "--width", width, "--height", height]
    args += cli_options(**options) + list(extra)
    if depth:
        args += ["--output-depth", out.with_name(out.stem + "_depth.png")]
    if ids:
        args += ["--output-ids", out.with_name(out.stem + "_ids.png")]
    proc = cli(*args)
    result = {"png": out, "color": decode_rgba(out), "stderr": proc.stderr}
    if depth:
        dpng = out.with_name(out.stem + "_depth.png")
        result["depth_png"] = dpng
        result["depth_raw"] = decode_grey16(dpng)
        text = png_text(dpng)
        result["near"], result["far"] = float(text["vkphong.near"]), float(text["vkphong.far"])
    if ids:
        ipng = out.with_name(out.stem + "_ids.png")
        result["ids_png"] = ipng
        result["ids"] = decode_grey16(ipng)
        result["legend"] = json.loads(ipng.with_suffix(".json").read_text())
    return result


def cli_batch_raw(scene, width, height, batch_args, manifest=None, **options):
    """A CLI batch with `-o -`: the list of (H, W, 4) uint8 frames it wrote on stdout, in order."""
    args = ["capture", scene, "-o", "-", "--width", width, "--height", height, "--progress", "none"]
    args += list(batch_args) + cli_options(**options)
    if manifest is not None:
        args += ["--manifest", manifest]
    proc = cli(*args)
    frame = width * height * 4
    assert len(proc.stdout) % frame == 0, "%d bytes is not a whole number of %dx%d frames" % (
        len(proc.stdout), width, height)
    data = np.frombuffer(proc.stdout, dtype=np.uint8)
    return [data[i * frame:(i + 1) * frame].reshape(height, width, 4).copy()
            for i in range(len(proc.stdout) // frame)]


def read_manifest(path):
    return [json.loads(line) for line in Path(path).read_text().splitlines() if line.strip()]


# ----------------------------------------------------------------------------- comparisons

def describe_difference(actual, expected):
    """A short account of where two images differ, for assert messages."""
    if actual.shape != expected.shape:
        return "shapes %s and %s" % (actual.shape, expected.shape)
    diff = np.any(actual != expected, axis=-1) if actual.ndim == 3 else (actual != expected)
    ys, xs = np.nonzero(diff)
    if len(ys) == 0:
        return "identical"
    y, x = ys[0], xs[0]
    return "%d of %d pixels differ, first at (x=%d, y=%d): %s vs %s; max |difference| %d" % (
        len(ys), diff.size, x, y, actual[y, x].tolist(), expected[y, x].tolist(),
        int(np.max(np.abs(actual.astype(np.int32) - expected.astype(np.int32)))))


def assert_same_image(actual, expected, what="image"):
    assert isinstance(actual, np.ndarray), "%s: not a NumPy array but %r" % (what, type(actual))
    assert actual.dtype == expected.dtype, "%s: dtype %s, expected %s" % (what, actual.dtype, expected.dtype)
    assert actual.shape == expected.shape, "%s: shape %s, expected %s" % (what, actual.shape, expected.shape)
    assert np.array_equal(actual, expected), "%s: %s" % (what, describe_difference(actual, expected))


def json_equal(actual, expected, path="$"):
    """Asserts a module dict equals the CLI's parsed JSON: same keys, lists of the same length,
    strings, booleans, None and integers exactly; floats as the same float32 (the CLI prints a
    float32 as the shortest decimal that reads back as it, so 0.49999997 in the JSON and the
    float32 0.49999997 as a double are the same number, not the same double)."""
    if isinstance(expected, dict):
        assert isinstance(actual, dict), "%s: %r is not a dict" % (path, actual)
        assert list(actual.keys()) == list(expected.keys()) or set(actual) == set(expected), (
            "%s: keys %s, expected %s" % (path, sorted(actual), sorted(expected)))
        for key in expected:
            json_equal(actual[key], expected[key], "%s.%s" % (path, key))
    elif isinstance(expected, list):
        assert isinstance(actual, (list, tuple)), "%s: %r is not a list" % (path, actual)
        assert len(actual) == len(expected), "%s: %d items, expected %d" % (path, len(actual), len(expected))
        for i, (a, e) in enumerate(zip(actual, expected)):
            json_equal(a, e, "%s[%d]" % (path, i))
    elif expected is None or isinstance(expected, (str, bool)):
        assert actual == expected and type(actual) is type(expected), (
            "%s: %r, expected %r" % (path, actual, expected))
    elif isinstance(expected, int):
        assert isinstance(actual, (int, np.integer)) and not isinstance(actual, bool) and actual == expected, (
            "%s: %r, expected the integer %r" % (path, actual, expected))
    elif isinstance(expected, float):
        assert isinstance(actual, (float, int, np.floating)) and not isinstance(actual, bool), (
            "%s: %r, expected the number %r" % (path, actual, expected))
        if math.isnan(expected):
            assert math.isnan(actual), "%s: %r, expected NaN" % (path, actual)
        else:
            assert np.float32(actual) == np.float32(expected), (
                "%s: %r, expected %r (as float32: %r vs %r)" % (path, actual, expected,
                                                              np.float32(actual), np.float32(expected)))
    else:
        raise TypeError("%s: unexpected JSON value %r" % (path, expected))


# ----------------------------------------------------------------------------- scenes

def write_scene(directory, name, scene):
    path = Path(directory) / name
    path.write_text(json.dumps(scene, indent=1))
    return path


def box_scene(boxes, camera=None, background=(0.0, 0.0, 0.0)):
    """A scene of boxes, each {"name", "center": (x, y, z), "size": (sx, sy, sz)}: the built-in
    unit box scaled then translated, a material with ka so every covered pixel is lit above
    the black background, one directional light from the eye's side."""
    camera = camera or {"eye": [0, 0, 10], "center": [0, 0, 0], "up": [0, 1, 0],
                        "fovy": 30, "near": 1, "far": 20}
    materials, children = {}, []
    for i, box in enumerate(boxes):
        materials["m%d" % i] = {"ka": [0.3 + 0.2 * (i % 3), 0.4, 0.5 - 0.1 * i],
                                "kd": [0.5, 0.3 + 0.2 * (i % 2), 0.4]}
        children.append({"name": box["name"],
                         "transform": [{"translate": list(box["center"])}],
                         "geometry": [{"mesh": "box", "material": "m%d" % i,
                                       "transform": [{"scale": list(box.get("size", (1, 1, 1)))}]}]})
    return {"format": "vkphong-scene/1", "camera": camera, "background": list(background),
            "lighting": {"ambient": [0.5, 0.5, 0.5],
                         "lights": [{"type": "directional", "to_light": [0.3, 0.4, 1],
                                     "intensity": [0.6, 0.6, 0.6]}]},
            "materials": materials, "root": {"name": "world", "children": children}}


# ----------------------------------------------------------------------------- fixtures

@pytest.fixture(scope="session")
def vk():
    """The module under test. Not importorskip: a module that does not import is a failure."""
    import vkphong
    return vkphong


@pytest.fixture(scope="session")
def renderer_for(vk):
    """renderer_for(width, height, samples=1): one Renderer per size for the whole process."""
    cache = {}

    def get(width, height, samples=1):
        key = (width, height, samples)
        if key not in cache:
            cache[key] = vk.Renderer(width, height, samples=samples)
        return cache[key]

    return get


@pytest.fixture
def out_dir(tmp_path):
    return tmp_path
